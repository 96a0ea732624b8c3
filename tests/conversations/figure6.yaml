conversation: "Thesis Figure 6: the top-left purple square (NOQ 3)"
flow: thesis
scene: ../../examples/scenes/figure6.json
turns:
  - asks: shape
    candidates: [0, 1, 2, 3, 4, 5]
    answer: square
  - asks: color
    text: "4 squares"
    candidates: [0, 1, 2, 3]
    answer: purple
  - asks: location
    text: left
    candidates: [0, 1]
    region: [0, 0, 320, 480]
    answer: "yes"
  - asks: confirm
    candidates: [0]
    text: "purple square at top left"
    answer: "yes"
result:
  outcome: identified
  object: 0
  questions: 3

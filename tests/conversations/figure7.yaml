conversation: "Thesis Figure 7: shape not found, colour over the whole scene (NOQ 3)"
flow: thesis
scene: ../../examples/scenes/figure7.json
turns:
  - asks: shape
    answer: square
  - asks: color
    text: "no square"
    candidates: [0, 1, 2, 3]
    answer: red
  - asks: location
    candidates: [0, 1]
    text: left
    answer: "yes"
  - asks: confirm
    candidates: [0]
    answer: "yes"
result:
  outcome: identified
  object: 0
  questions: 3

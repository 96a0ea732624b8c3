conversation: "adaptive.yaml on Figure 6: colour first (it tells more than shape), then a numbered choice"
flow: adaptive
scene: ../../examples/scenes/figure6.json
turns:
  - asks: color
    text: "6 objects could be it"
    candidates: [0, 1, 2, 3, 4, 5]
    answer: purple
  - asks: choose
    text: "1: the purple square at top left; 2: the purple square at bottom right"
    candidates: [0, 1]
    answer: "1"
  - asks: confirm
    candidates: [0]
    answer: "yes"
result:
  outcome: identified
  object: 0
  questions: 2

conversation: "An ordinal: the second fork from the left"
flow: adaptive
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    answer: the second fork from the left
  - asks: confirm
    candidates: [7]
    answer: "yes"
result: {outcome: identified, object: 7, questions: 1}

conversation: "A size superlative: the biggest plate"
flow: adaptive
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    answer: I'd like the biggest plate
  - asks: confirm
    text: "the white plate at bottom left"
    answer: "yes"
result: {outcome: identified, object: 0, questions: 1}

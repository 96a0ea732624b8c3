conversation: "Negation: the fork that is not grey; 'not the red one, the mug'"
flow: adaptive
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    answer: not the red one, the mug
  - asks: confirm
    text: "the blue mug at bottom"
    answer: "no"
  - asks: color
    answer: the fork that is not grey
  - asks: confirm
    text: "the black fork at bottom right"
    answer: "yes"
result: {outcome: identified, object: 8, questions: 2}

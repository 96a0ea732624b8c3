conversation: "A description with a side: 'on the left' among the red mugs"
flow: adaptive
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    answer: the red mug on the left
  - asks: confirm
    text: "the red mug at top left"
    answer: "yes"
result: {outcome: identified, object: 3, questions: 1}

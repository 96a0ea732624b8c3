conversation: "Relations to a landmark: next to the blue plate; then, after a no, between the two white plates"
flow: adaptive
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    answer: the mug next to the blue plate
  - asks: confirm
    text: "the red mug at top right"
    answer: "no, the fork between the two white plates"
  - asks: confirm
    text: "the grey fork at centre"
    candidates: [6]
    answer: "yes"
result: {outcome: identified, object: 6, questions: 1}

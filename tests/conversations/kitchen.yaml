conversation: "kitchen.yaml on a kitchen table: what kind of thing (a cup is a mug here), then colour"
flow: kitchen
scene: ../../examples/scenes/kitchen_01.json
turns:
  - asks: category
    text: "What kind of thing is it?"
    answer: a teapot
  - asks: category
    reprompt: true
    text: "I can take: fork, kettle, mug, plate, spoon"
    answer: a cup please
  - asks: color
    text: "I see 1 red mug, 1 black mug. What colour is it?"
    candidates: [3, 9]
    answer: red
  - asks: confirm
    text: "the red mug at centre"
    answer: "yes"
result:
  outcome: identified
  object: 3
  questions: 2

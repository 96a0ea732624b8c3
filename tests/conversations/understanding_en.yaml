conversation: "Hints about what was asked, help that asks the question again, a correction with a side at 'is this it?'"
flow: kitchen
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: category
    answer: the mug
  - asks: color
    text: "I see 2 red mugs, 1 blue mug. What colour is it?"
    answer: asdfgh
  - asks: color
    reprompt: true
    messages: "I know no 'asdfgh' here; the colours I see are red and blue."
    answer: help
  - asks: color
    reprompt: false
    text: "I see 2 red mugs, 1 blue mug. What colour is it?"
    messages: "You can answer: red, blue."
    answer: red
  - asks: choose
    answer: "1"
  - asks: confirm
    text: "the red mug at top left"
    answer: no, the one on the right
  - asks: confirm
    candidates: [5]
    text: "Is this it: the red mug at top right?"
    answer: "yes"
result: {outcome: identified, object: 5, questions: 3}

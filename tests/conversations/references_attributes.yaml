conversation: "A whole description at the first question: category and colour in one breath, then yes (2 answers)"
flow: adaptive
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    text: "10 objects could be it. What colour is it?"
    answer: could you bring me the blue mug please
  - asks: confirm
    text: "Is this it: the blue mug at bottom?"
    answer: "yes"
result: {outcome: identified, object: 4, questions: 1}

conversation: "An ordinal with no side said, at an open question: counted from the left, and said so"
flow: adaptive
scene: ../../examples/scenes/figure26.json
turns:
  - asks: color
    answer: the second one
  - asks: confirm
    messages: "Counting from the left: number 2."
    text: "the green rectangle at top left"
    candidates: [3]
    answer: "yes"
result: {outcome: identified, object: 3, questions: 1}

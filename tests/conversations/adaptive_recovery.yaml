conversation: "adaptive.yaml recovers from wrong answers: a wrong colour, a no, an answer that fits nothing"
flow: adaptive
scene: ../../examples/scenes/figure6.json
turns:
  - asks: color
    answer: green            # wrong: the person means the purple square at top left
  - asks: confirm
    text: "green square"
    candidates: [3]
    answer: "no"
  - asks: color
    messages: "leaving out what you said no to"
    candidates: [0, 1, 2, 4, 5]
    answer: green            # fits none of the five left
  - asks: shape
    messages: "let me ask another way"
    candidates: [0, 1, 2, 4, 5]
    answer: square
  - asks: choose
    candidates: [0, 1, 2]
    answer: "the purple one at top left"
  - asks: confirm
    candidates: [0]
    answer: "yes"
result:
  outcome: identified
  object: 0
  questions: 4

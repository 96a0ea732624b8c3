conversation: "adaptive.yaml: 'none' rules out every object, so one answer was wrong and it starts afresh"
flow: adaptive
scene: ../../examples/scenes/figure7.json
turns:
  - asks: choose
    text: "4: the yellow circle at top"
    candidates: [0, 1, 2, 3]
    answer: none
  - asks: choose
    messages: "start afresh"
    candidates: [0, 1, 2, 3]
    answer: two
  - asks: confirm
    candidates: [1]
    answer: "yes"
result:
  outcome: identified
  object: 1
  questions: 2

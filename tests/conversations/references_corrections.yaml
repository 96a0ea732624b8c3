conversation: "Corrections: at 'is this it?' ('no, I meant the red one on the right'), and at a question ('no, sorry, a plate' at the numbered choice of mugs)"
flow: adaptive
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    answer: the mugs
  - asks: choose
    candidates: [3, 4, 5]
    answer: no, sorry, a plate
  - asks: choose
    candidates: [0, 1, 2]
    text: "Which one is it? 1: the white plate at bottom left"
    answer: the blue one
  - asks: confirm
    text: "the blue plate at top right"
    answer: no, I meant the big white one
  - asks: confirm
    text: "the white plate at bottom left"
    answer: "yes"
result: {outcome: identified, object: 0, questions: 3}

conversation: "adaptive.yaml: six red squares; shape and colour tell nothing, so it cuts the candidates in half"
flow: adaptive
scene: ../data/six_red_squares.json
turns:
  - asks: location
    text: "Is it one of the three on the left?"
    candidates: [0, 1, 2, 3, 4, 5]
    region: [0, 0, 320, 480]
    answer: right
  - asks: choose
    candidates: [3, 4, 5]
    answer: "1"
  - asks: confirm
    candidates: [3]
    answer: "yes"
result:
  outcome: identified
  object: 3
  questions: 2

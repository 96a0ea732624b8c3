conversation: "No-input and no-match reprompts escalate, then the declared exit runs"
flow: thesis
scene: ../../examples/scenes/figure6.json
turns:
  - asks: shape
    answer: ""
  - asks: shape
    reprompt: true
    text: "I did not get an answer"
    answer: banana
  - asks: shape
    reprompt: true
    text: "one word, one of: circle, square, rectangle"
    answer: hexagon
result:
  outcome: abandoned
  text: "could not understand"

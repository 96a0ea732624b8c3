conversation: "'start over' in the middle: every object a candidate again, from the flow's start; 'help' says what can be said"
flow: adaptive
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    answer: the forks
  - asks: choose
    candidates: [6, 7, 8]
    text: "1: the grey fork at centre, further left; 2: the grey fork at centre, further right"
    answer: help
  - asks: choose
    messages: "You can answer: 1, 2, 3, none. Or describe it in one go"
    answer: let's start over
  - asks: color
    candidates: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    answer: a teapot
  - asks: color
    reprompt: true
    messages: "I know no 'teapot' here; I see plates, mugs, forks and napkins."
    answer: the red napkin
  - asks: confirm
    answer: "yes"
result: {outcome: identified, object: 9, questions: 2}

conversation: "IVR menu: quit at the sub-flow's reprompt; the menu then asks its own question, from its first try"
flow: menu
scene: ../../examples/scenes/figure6.json
turns:
  - asks: menu
    answer: "1"
  - asks: shape
    answer: blah
  - asks: shape
    reprompt: true
    text: "I know: circle, square, rectangle"
    answer: quit
  - asks: menu
    messages: "Stopped"
    reprompt: false
    text: "1: Try again; 9: Quit. Press * for the main menu."
    answer: square
  - asks: menu
    reprompt: true
    text: "Sorry, \"square\" is not an option"
    answer: "9"
result:
  outcome: abandoned
  text: "Goodbye"

conversation: "IVR menu: clutter, inventory, repeat, then find an object through the sub-flow"
flow: menu
scene: ../../examples/scenes/figure6.json
turns:
  - asks: menu
    text: "1: Find an object"
    answer: "2"
  - asks: menu
    messages: "I see 6 objects"
    answer: three
  - asks: menu
    messages: "2 purple squares"
    answer: "0"
  - asks: menu
    answer: "7"
  - asks: menu
    reprompt: true
    text: "is not an option"
    answer: "1"
  - asks: shape
    answer: circel
  - asks: confirm
    text: "red circle"
    answer: "nope"
  - asks: menu
    messages: "may be occluded"
    text: "Try again"
    answer: "*"
  - asks: menu
    text: "Main menu"
    answer: find an object
  - asks: shape
    answer: the square ones
  - asks: color
    answer: banana
  - asks: color
    reprompt: true
    text: "I know: yellow, green, purple"
    answer: pruple
  - asks: location
    answer: left
  - asks: confirm
    answer: correct
result:
  outcome: identified
  object: 0
  text: "I will fetch the purple square at top left"

conversation: "The menu flow's French prompt table"
flow: menu
locale: fr
scene: ../../examples/scenes/figure6.json
turns:
  - asks: menu
    text: "Menu principal. 1: Trouver un objet"
    answer: "9"
result:
  outcome: abandoned
  questions: 0

conversation: "A side no object is on: said, with its gender, then the nearest offered"
flow: adaptive
locale: es
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    answer: la taza azul a la derecha
  - asks: confirm
    messages: "No hay ninguna taza azul a la derecha; la taza azul está abajo en el centro."
    text: "¿Es esta: la taza azul abajo en el centro?"
    answer: sí
result: {outcome: identified, object: 4, questions: 1}

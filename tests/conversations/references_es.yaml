conversation: "Spanish answers: 'la taza roja a la izquierda', a correction 'no, la roja de la derecha', sí"
flow: adaptive
locale: es
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    text: "Podría ser cualquiera de 10 objetos. ¿De qué color es?"
    answer: ¿me traes la taza azul, por favor?
  - asks: confirm
    text: "¿Es esta: la taza azul abajo en el centro?"
    answer: no, la roja de la derecha
  - asks: confirm
    text: "la taza roja arriba a la derecha"
    answer: sí
result: {outcome: identified, object: 5, questions: 1}

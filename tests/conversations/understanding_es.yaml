conversation: "'ni la roja ni la azul' leaves neither the red objects nor the blue ones"
flow: adaptive
locale: es
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    answer: ni la roja ni la azul
  - asks: color
    candidates: [0, 1, 6, 7, 8]
    answer: el tenedor negro
  - asks: confirm
    text: "¿Es este: el tenedor negro"
    answer: sí
result: {outcome: identified, object: 8, questions: 2}

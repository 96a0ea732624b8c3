conversation: "announce: workload en español; «¿es difícil?» en cualquier pregunta"
flow: flows/announce.yaml
scene: ../../examples/scenes/kitchen_table.json
locale: es
turns:
  - asks: color
    messages: "La mesa está moderadamente desordenada; la mayoría de las cosas aquí llevan unas 2 preguntas."
    answer: "¿es difícil?"
  - asks: color
    messages: "Aún pueden ser 10 cosas, en una mesa moderadamente desordenada; la mayoría llevan unas 2 preguntas más."
    answer: blanco
  - asks: size
    candidates: [0, 1]
    answer: grande
  - asks: confirm
    answer: sí
result:
  outcome: identified
  object: 0
  questions: 2

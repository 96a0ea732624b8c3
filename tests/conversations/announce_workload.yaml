conversation: "announce: workload on the kitchen table: the first prompt says how hard it is; 'how hard is it?' answers for the candidates left"
flow: flows/announce.yaml
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: color
    messages: "The table is moderately cluttered; most things here take about 2 questions."
    text: "10 objects could be it"
    answer: how hard is it?
  - asks: color
    messages: "10 things could still be it; among them it is moderately cluttered, and most take about 2 more questions."
    answer: white
  - asks: size
    candidates: [0, 1]
    answer: "how hard is it?"
  - asks: size
    messages: "2 things could still be it; among them it is not cluttered, and most take about 1 more question."
    answer: large
  - asks: confirm
    answer: "How hard is it?"
  - asks: confirm
    messages: "Only one thing is left: no more questions, just tell me whether it is the one."
    answer: "yes"
result:
  outcome: identified
  object: 0
  questions: 2
  text: "after 2 questions"

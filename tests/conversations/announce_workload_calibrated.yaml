conversation: "announce: workload with a calibrated categories file: the same table is said to be harder"
flow: flows/announce.yaml
scene: ../../examples/scenes/kitchen_table.json
categories: flows/strict_categories.yaml
turns:
  - asks: color
    messages: "The table is very, very cluttered; most things here take about 2 questions."
    answer: white
  - asks: size
    answer: large
  - asks: confirm
    answer: "yes"
result:
  outcome: identified
  object: 0
  questions: 2

conversation: "announce: workload en français; « c'est difficile ? » à toute question"
flow: flows/announce.yaml
scene: ../../examples/scenes/kitchen_table.json
locale: fr
turns:
  - asks: color
    messages: "La table est moyennement encombrée ; la plupart des objets ici demandent environ 2 questions."
    answer: "c'est difficile ?"
  - asks: color
    messages: "10 objets sont encore possibles, sur une table moyennement encombrée ; la plupart demandent encore environ 2 questions."
    answer: blanche
  - asks: size
    candidates: [0, 1]
    answer: grande
  - asks: confirm
    answer: oui
result:
  outcome: identified
  object: 0
  questions: 2

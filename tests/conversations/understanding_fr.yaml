conversation: "French agreement ('est-elle', 'Laquelle', 'aucune', 'celle-ci') and a hint about colours"
flow: kitchen
locale: fr
scene: ../../examples/scenes/kitchen_table.json
turns:
  - asks: category
    answer: la tasse
  - asks: color
    text: "Je vois 2 tasses rouges, 1 tasse bleue. De quelle couleur est-elle ?"
    answer: qsdf
  - asks: color
    reprompt: true
    messages: "Je ne connais pas de « qsdf » ici ; les couleurs que je vois : rouge et bleu."
    answer: rouge
  - asks: choose
    text: "Laquelle est-ce ? 1: la tasse rouge en haut à gauche; 2: la tasse rouge en haut à droite (ou aucune)"
    answer: celle de droite
  - asks: confirm
    text: "Est-ce celle-ci : la tasse rouge en haut à droite ?"
    answer: oui
result: {outcome: identified, object: 5, questions: 3}

conversation: "Thesis Figure 8: the object is occluded; 'no' at 'is this it?' (NOQ = 50)"
flow: thesis
scene: ../../examples/scenes/figure8.json
turns:
  - asks: shape
    answer: rectangle
  - asks: confirm
    candidates: [1]
    text: "blue rectangle"
    answer: "no"
result:
  outcome: not_identified
  object: null
  questions: 50
  text: "may be occluded"

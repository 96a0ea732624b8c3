conversation: "Thesis halving: left/right then top/bottom of the current region, even when needless"
flow: thesis
scene:
  width: 640
  height: 480
  objects:
    - {id: 0, shape: circle, color: red, bbox: [40, 40, 40, 40]}
    - {id: 1, shape: circle, color: red, bbox: [40, 400, 40, 40]}
    - {id: 2, shape: circle, color: red, bbox: [200, 300, 40, 40]}
turns:
  - {asks: shape, answer: circle}
  - {asks: color, answer: red}
  - {asks: location, text: left, region: [0, 0, 320, 480], candidates: [0, 1, 2], answer: "yes"}
  - {asks: location, text: top, region: [0, 0, 320, 240], candidates: [0, 1, 2], answer: "no"}
  - {asks: location, text: left, region: [0, 240, 160, 480], candidates: [1, 2], answer: "yes"}
  - {asks: confirm, candidates: [1], answer: "yes"}
result: {outcome: identified, object: 1, questions: 5}

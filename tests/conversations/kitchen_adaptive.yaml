conversation: "adaptive.yaml on a white tableware set: colour tells nothing here, so it asks what kind of thing"
flow: adaptive
scene:
  width: 640
  height: 480
  objects:
    - {id: 0, category: mug, color: white, bbox: [20, 20, 50, 50]}
    - {id: 1, category: plate, color: white, bbox: [200, 20, 90, 90]}
    - {id: 2, category: mug, color: white, bbox: [400, 30, 50, 50]}
    - {id: 3, category: plate, color: white, bbox: [520, 20, 90, 90]}
    - {id: 4, category: plate, color: white, bbox: [20, 300, 90, 90]}
    - {id: 5, category: mug, color: white, bbox: [220, 320, 50, 50]}
    - {id: 6, category: plate, color: white, bbox: [380, 300, 90, 90]}
    - {id: 7, category: mug, color: white, bbox: [560, 330, 50, 50]}
turns:
  - asks: category
    text: "8 objects could be it. What kind of thing is it?"
    answer: a mgu
  - asks: category
    reprompt: true
    text: "I know: mug, plate"
    answer: the mugs
  - asks: choose
    candidates: [0, 2, 5, 7]
    text: "1: the white mug at top left"
    answer: "1"
  - asks: confirm
    answer: "yes"
result:
  outcome: identified
  object: 0
  questions: 2

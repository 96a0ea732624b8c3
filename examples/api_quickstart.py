"""The README's API example: a scripted person finds the red square."""

from itr_engine import Engine, Scene, SceneObject

engine = Engine.from_yaml("thesis")     # a packaged flow by name, or a file; Engine.default() = the thesis flow
# scene = engine.perceive("examples/scenes/figure23.jpg")   # or a BGR array, a camera index, a video
scene = Scene(width=640, height=480, objects=[
    SceneObject(id=0, shape="square", color="red", bbox=(10, 20, 50, 50)),
    SceneObject(id=1, shape="square", color="blue", bbox=(400, 300, 60, 60)),
    SceneObject(id=2, shape="circle", color="red", bbox=(200, 100, 80, 80)),
    SceneObject(id=3, shape="square", color="red", bbox=(500, 60, 50, 50)),
])

session = engine.start(scene)
person = {"shape": "square", "color": "red", "location": "yes", "confirm": "yes"}
while not session.finished:
    p = session.prompt                 # Prompt(kind, text, options, region, candidates)
    print("robot:", p.text)
    print("person:", person[p.kind])
    session.answer(person[p.kind])     # free text, as a person types it
r = session.result                     # Result(outcome, object, questions)
print(session.prompt.text)
print(r.outcome, r.object, r.questions)

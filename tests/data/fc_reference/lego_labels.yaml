# Hand labels for the four LEGO photographs (labelled by looking at each image).
# Each brick: where it is (a pixel near its middle, in the original image), its shape seen
# from above (rectangle or square; the round 2x2 brick is a circle) and its colour in our
# vocabulary; `also` lists other colour words a person might fairly use.
# `ignore` lists things on the floor that are not bricks (a detection there is not counted
# as a false positive, nor as a brick).
lego_image_10.jpg:
  bricks:
    - {at: [117, 237], shape: rectangle, color: blue, note: "light blue (azure) 1x6 plate"}
    - {at: [427, 83], shape: rectangle, color: green, note: "lime 2x4 brick"}
    - {at: [343, 593], shape: rectangle, color: yellow, also: [green], note: "yellowish-green 1x4 brick"}
  ignore: []
lego_image_14.jpg:
  bricks:
    - {at: [164, 273], shape: rectangle, color: brown, note: "reddish brown 2x3 brick"}
    - {at: [420, 417], shape: rectangle, color: blue, note: "blue 1x4 plate"}
    - {at: [317, 617], shape: square, color: green, note: "green 2x2 plate"}
  ignore:
    - {at: [520, 120], note: "yellow board along the top right"}
lego_image_277.jpg:
  bricks:
    - {at: [120, 187], shape: rectangle, color: red, note: "dark red 2x6 brick"}
    - {at: [611, 264], shape: square, color: pink, note: "pink 2x2 brick"}
    - {at: [420, 473], shape: rectangle, color: blue, also: [white], note: "light blue 1x4 brick"}
  ignore:
    - {at: [690, 100], note: "white string"}
lego_image_605.jpg:
  bricks:
    - {at: [327, 131], shape: circle, color: purple, note: "purple round 2x2 brick"}
    - {at: [449, 129], shape: square, color: blue, note: "azure 2x2 brick"}
    - {at: [547, 247], shape: rectangle, color: green, note: "dark green 1x2 brick"}
    - {at: [289, 309], shape: rectangle, color: green, note: "lime 2x4 brick"}
    - {at: [531, 423], shape: rectangle, color: white, note: "white 2x6 plate"}
    - {at: [347, 480], shape: rectangle, color: grey, also: [white], note: "light grey 1x4 tile"}
  ignore:
    - {at: [400, 245], note: "bolt and washer on the pot"}

# Hand labels, development half (used while tuning perception). Labelled as
# tests/data/fc_reference/lego_labels.yaml is: each brick a pixel near its middle (in this
# image as stored), its shape seen from above and its colour in our vocabulary (`also`: other
# words a person might fairly use). `ignore`: things that are not bricks (hands, tools, screws
# in the table, tangram pieces already put together into a figure, a tangram parallelogram,
# which is none of the four shapes); a detection holding an ignore point (`at`), or whose middle
# is in an ignore box (`box`: x, y, w, h, for a figure put together or hands), counts neither way.
# The split into this half and test.yaml was fixed before perception was run on either.
tr_three_bricks_black.jpg:
  bricks:
    - {at: [190, 430], shape: rectangle, color: yellow, also: [brown, white], note: "tan (beige) 2x4 brick, seen at an angle"}
    - {at: [290, 690], shape: rectangle, color: white, also: [grey], note: "white 1x4 brick, seen at an angle"}
    - {at: [605, 560], shape: square, color: grey, note: "light grey 2x2 plate"}
  ignore: []
tangram_bateau_4_right.jpg:
  bricks:
    - {at: [218, 160], shape: triangle, color: black, note: "medium triangle, a hand's fingers over its left half"}
    - {at: [300, 150], shape: triangle, color: black, note: "large triangle"}
    - {at: [300, 181], shape: triangle, color: black, note: "small triangle against the large one"}
    - {at: [302, 218], shape: square, color: black, note: "square"}
    - {at: [328, 277], shape: triangle, color: black, note: "medium triangle against the parallelogram"}
    - {at: [441, 238], shape: triangle, color: black, note: "small triangle on its own"}
  ignore:
    - {box: [555, 30, 170, 140], note: "a figure put together from the other set"}
    - {box: [0, 100, 230, 230], note: "hands"}
    - {at: [335, 228], note: "parallelogram"}
    - {at: [940, 300], note: "tools and a bag beside the table"}
    - {at: [960, 390], note: "tools and a bag beside the table"}
    - {at: [437, 345], note: "screw in the table"}
    - {at: [540, 345], note: "screw in the table"}
    - {at: [435, 485], note: "screw in the table"}
    - {at: [540, 484], note: "screw in the table"}
    - {at: [485, 535], note: "bracket at the table's edge"}
tangram_cygne_23_left.jpg:
  bricks:
    - {at: [745, 150], shape: triangle, color: black, note: "large triangle"}
    - {at: [795, 90], shape: triangle, color: black, note: "small triangle"}
    - {at: [818, 125], shape: triangle, color: black, note: "medium triangle"}
    - {at: [627, 188], shape: square, color: black, note: "square"}
    - {at: [655, 225], shape: triangle, color: black, note: "large triangle against the square"}
  ignore:
    - {box: [140, 75, 120, 190], note: "a figure put together from the other set"}
    - {box: [630, 0, 130, 120], note: "hands"}
    - {box: [770, 0, 130, 70], note: "hands"}
    - {box: [0, 0, 80, 40], note: "hands"}
    - {box: [0, 310, 95, 100], note: "hands"}
    - {at: [672, 90], note: "parallelogram under a hand"}
    - {at: [940, 300], note: "tools and a bag beside the table"}
    - {at: [960, 390], note: "tools and a bag beside the table"}
    - {at: [437, 345], note: "screw in the table"}
    - {at: [540, 345], note: "screw in the table"}
    - {at: [435, 485], note: "screw in the table"}
    - {at: [540, 484], note: "screw in the table"}
    - {at: [485, 535], note: "bracket at the table's edge"}
tangram_cygne_20_left.jpg:
  bricks:
    - {at: [505, 52], shape: triangle, color: black, note: "small triangle"}
    - {at: [574, 66], shape: triangle, color: black, note: "large triangle, against the two on its right"}
    - {at: [597, 96], shape: triangle, color: black, note: "small triangle between the large and the medium one"}
    - {at: [606, 116], shape: triangle, color: black, note: "medium triangle"}
    - {at: [492, 146], shape: square, color: black, note: "square"}
    - {at: [512, 172], shape: triangle, color: black, note: "large triangle below the square"}
  ignore:
    - {at: [523, 72], note: "parallelogram"}
    - {box: [100, 55, 110, 155], note: "a figure put together from the other set"}
    - {box: [0, 0, 100, 260], note: "hands"}
    - {box: [615, 0, 110, 165], note: "a hand and its arm"}
    - {box: [690, 90, 110, 260], note: "tools and a bag beside the table"}
    - {at: [340, 268], note: "screw in the table"}
    - {at: [420, 268], note: "screw in the table"}
    - {at: [340, 378], note: "screw in the table"}
    - {at: [420, 378], note: "screw in the table"}
    - {at: [380, 410], note: "bracket at the table's edge"}
tangram_cygne_21_left.jpg:
  bricks:
    - {at: [507, 86], shape: triangle, color: black, note: "small triangle beside a hand"}
    - {at: [561, 104], shape: triangle, color: black, note: "small triangle above the square"}
    - {at: [585, 114], shape: triangle, color: black, note: "large triangle against the square and the small one"}
    - {at: [556, 136], shape: square, color: black, note: "square"}
    - {at: [479, 169], shape: triangle, color: black, note: "large triangle"}
    - {at: [586, 182], shape: triangle, color: black, note: "medium triangle, fingers over its right corner"}
  ignore:
    - {box: [440, 0, 58, 115], note: "hand and the parallelogram under it"}
    - {box: [600, 90, 110, 120], note: "hand"}
    - {box: [690, 40, 110, 70], note: "the arm of that hand"}
    - {box: [498, 0, 55, 38], note: "the fingers of the other hand"}
    - {box: [100, 55, 110, 155], note: "a figure put together from the other set"}
    - {box: [690, 90, 110, 260], note: "tools and a bag beside the table"}
    - {at: [340, 268], note: "screw in the table"}
    - {at: [420, 268], note: "screw in the table"}
    - {at: [340, 378], note: "screw in the table"}
    - {at: [420, 378], note: "screw in the table"}
    - {at: [380, 410], note: "bracket at the table's edge"}
# Side views of coloured toys on cloth and wood (Visillect/colorsegdataset, IITP-diffuse): a
# shape is the outline a person sees (a ball a circle, a cube a square, a standing or lying
# prism the rectangle of its long face, a pyramid a triangle); a ball of red, yellow and blue
# panels is labelled red with the other two fair.
iitp_fan_ball.jpg:
  bricks:
    - {at: [305, 255], shape: triangle, color: brown, also: [yellow, white, orange], note: "unpainted wooden triangle block"}
    - {at: [475, 265], shape: circle, color: red, also: [blue, yellow], note: "ball of red, yellow and blue panels"}
    - {at: [245, 365], shape: circle, color: yellow, note: "yellow ball"}
    - {at: [335, 395], shape: circle, color: orange, also: [yellow, pink], note: "peach-orange ball"}
    - {at: [448, 430], shape: circle, color: pink, also: [purple], note: "magenta ball"}
    - {at: [595, 385], shape: rectangle, color: yellow, note: "yellow box behind the magenta ball"}
  ignore:
    - {box: [100, 280, 110, 90], note: "blue bubble wand"}
iitp_prisms_cube.jpg:
  bricks:
    - {at: [395, 240], shape: rectangle, color: yellow, note: "standing triangular prism"}
    - {at: [250, 440], shape: rectangle, color: blue, also: [green], note: "teal triangular prism lying on its side"}
    - {at: [575, 400], shape: square, color: blue, also: [purple, black], note: "dark navy cube"}
  ignore: []
iitp_pyramid_prisms_cube.jpg:
  bricks:
    - {at: [190, 300], shape: triangle, color: orange, note: "orange pyramid"}
    - {at: [320, 420], shape: rectangle, color: blue, also: [green], note: "light teal triangular prism lying on its side"}
    - {at: [445, 265], shape: rectangle, color: yellow, note: "standing triangular prism"}
    - {at: [585, 405], shape: square, color: blue, also: [purple, black], note: "dark navy cube"}
  ignore: []
iitp_scene1_grey.jpg:
  bricks:
    - {at: [220, 390], shape: square, color: blue, also: [purple], note: "blue cube"}
    - {at: [385, 330], shape: circle, color: red, also: [yellow, blue], note: "ball of red, yellow and blue panels"}
    - {at: [565, 160], shape: triangle, color: orange, also: [yellow], note: "orange pyramid on the prism"}
    - {at: [575, 335], shape: rectangle, color: yellow, note: "standing yellow prism under the pyramid"}
    - {at: [515, 465], shape: circle, color: blue, also: [green], note: "teal ball of wool"}
  ignore: []
iitp_scene2_orange.jpg:
  bricks:
    - {at: [265, 315], shape: circle, color: red, also: [yellow, blue], note: "ball of panels, partly behind the cube"}
    - {at: [255, 455], shape: square, color: blue, note: "blue cube"}
    - {at: [520, 150], shape: triangle, color: orange, also: [yellow], note: "orange pyramid on the prism, on an orange cloth"}
    - {at: [520, 310], shape: rectangle, color: yellow, note: "standing yellow prism"}
    - {at: [535, 445], shape: circle, color: blue, also: [green], note: "teal ball of wool"}
  ignore: []
iitp_sphere_ball.jpg:
  bricks:
    - {at: [205, 265], shape: circle, color: yellow, also: [white], note: "pale yellow ball"}
    - {at: [570, 335], shape: circle, color: red, also: [blue, yellow], note: "ball of red, yellow and blue panels"}
  ignore: []
iitp_wool_sphere.jpg:
  bricks:
    - {at: [365, 265], shape: circle, color: red, also: [yellow, blue], note: "ball of red, yellow and blue panels"}
    - {at: [240, 410], shape: circle, color: blue, also: [green], note: "teal ball of wool"}
    - {at: [600, 370], shape: circle, color: yellow, also: [orange], note: "yellow ball of wool"}
  ignore: []

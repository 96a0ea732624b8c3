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

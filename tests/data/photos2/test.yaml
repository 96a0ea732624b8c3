# Hand labels, test half: not looked at while perception was tuned (see dev.yaml for how
# they are written). The split was fixed before perception was run on either half.
tr_blue_grey_bricks.jpg:
  bricks:
    - {at: [240, 85], shape: square, color: blue, note: "blue 2x2 brick"}
    - {at: [125, 260], shape: rectangle, color: blue, note: "blue 1x6 brick, seen at an angle"}
    - {at: [410, 255], shape: rectangle, color: grey, also: [white], note: "light grey 2x4 plate"}
  ignore: []
tangram_bateau_8_right.jpg:
  bricks:
    - {at: [200, 185], shape: triangle, color: black, note: "large triangle"}
    - {at: [190, 257], shape: triangle, color: black, note: "large triangle"}
    - {at: [300, 180], shape: triangle, color: black, note: "small triangle"}
    - {at: [301, 218], shape: square, color: black, note: "square"}
    - {at: [325, 275], shape: triangle, color: black, note: "medium triangle against the parallelogram"}
    - {at: [303, 298], shape: triangle, color: black, note: "small triangle against the medium one"}
  ignore:
    - {box: [550, 160, 175, 145], note: "a figure put together from the other set"}
    - {at: [335, 235], note: "parallelogram"}
    - {at: [940, 300], note: "tools and a bag beside the table"}
    - {at: [960, 390], note: "tools and a bag beside the table"}
    - {at: [437, 345], note: "screw in the table"}
    - {at: [540, 345], note: "screw in the table"}
    - {at: [435, 485], note: "screw in the table"}
    - {at: [540, 484], note: "screw in the table"}
    - {at: [485, 535], note: "bracket at the table's edge"}
tangram_coeur_10_right.jpg:
  bricks:
    - {at: [215, 70], shape: triangle, color: black, note: "small triangle"}
    - {at: [230, 121], shape: square, color: black, note: "square"}
  ignore:
    - {box: [585, 135, 160, 135], note: "a figure put together from the other set"}
    - {box: [135, 125, 115, 175], note: "four triangles put together"}
    - {box: [0, 140, 60, 130], note: "hands"}
    - {at: [285, 80], note: "parallelogram"}
    - {at: [940, 300], note: "tools and a bag beside the table"}
    - {at: [960, 390], note: "tools and a bag beside the table"}
    - {at: [437, 345], note: "screw in the table"}
    - {at: [540, 345], note: "screw in the table"}
    - {at: [435, 485], note: "screw in the table"}
    - {at: [540, 484], note: "screw in the table"}
    - {at: [485, 535], note: "bracket at the table's edge"}
tangram_bol_2_left.jpg:
  bricks:
    - {at: [610, 80], shape: triangle, color: black, note: "small triangle"}
    - {at: [633, 175], shape: square, color: black, note: "square"}
    - {at: [716, 150], shape: triangle, color: black, note: "small triangle beside the pieces under the hands"}
  ignore:
    - {box: [195, 75, 110, 215], note: "a figure put together from the other set"}
    - {box: [735, 0, 150, 190], note: "pieces and hands"}
    - {box: [0, 120, 60, 140], note: "hands"}
    - {at: [780, 140], note: "pieces under the hands"}
    - {at: [845, 150], note: "pieces under the hands"}
    - {at: [940, 300], note: "tools and a bag beside the table"}
    - {at: [960, 390], note: "tools and a bag beside the table"}
    - {at: [437, 345], note: "screw in the table"}
    - {at: [540, 345], note: "screw in the table"}
    - {at: [435, 485], note: "screw in the table"}
    - {at: [540, 484], note: "screw in the table"}
    - {at: [485, 535], note: "bracket at the table's edge"}

# Kitchen objects for generated kitchen scenes (itr_engine.testing.kitchen_scene): the
# categories of the thesis' Appendix B (507 objects in 27 scenes), each as often as there
# (`weight`: its count in Appendix B), the colours it comes in (the first most often; orange
# plastic things too: "orange" is also a fruit's name, a word a dialogue must read right),
# what it is made of, and its size on a 640x480 image of a table seen from above
# ([width, height] ranges in pixels; long things lie either way).
categories:
  plate:    {weight: 136, colors: [white, blue, green, red, yellow, orange], material: [ceramic, plastic], size: [[80, 110], [80, 110]]}
  mug:      {weight: 80, colors: [red, blue, white, yellow, green, black, orange], material: [ceramic], size: [[38, 55], [38, 55]]}
  spoon:    {weight: 74, colors: [grey, white, red, orange], material: [metal, plastic], size: [[14, 22], [70, 95]], long: true}
  fork:     {weight: 61, colors: [grey, black], material: [metal, plastic], size: [[14, 22], [75, 100]], long: true}
  knife:    {weight: 59, colors: [grey, black], material: [metal], size: [[12, 18], [85, 110]], long: true}
  utensil:  {weight: 26, colors: [black, grey, red, orange], material: [plastic, wood], size: [[16, 26], [80, 105]], long: true}
  glass:    {weight: 24, colors: [white, blue, green], material: [glass], size: [[34, 48], [34, 48]]}
  pan:      {weight: 15, colors: [black, grey, red], material: [metal], size: [[95, 118], [95, 118]]}
  pot:      {weight: 5, colors: [grey, red, black], material: [metal], size: [[80, 105], [80, 105]]}
  tall pot: {weight: 5, colors: [grey, black], material: [metal], size: [[70, 90], [70, 90]]}
  kettle:   {weight: 5, colors: [white, grey, red, black], material: [metal, plastic], size: [[60, 80], [60, 80]]}
  strainer: {weight: 5, colors: [grey, white], material: [metal, plastic], size: [[60, 85], [60, 85]]}
  spatula:  {weight: 5, colors: [black, red, grey, orange], material: [plastic, wood], size: [[20, 30], [80, 105]], long: true}
  napkin:   {weight: 3, colors: [white, red, yellow, blue, orange], material: [paper, cloth], size: [[55, 80], [55, 80]]}
  lid:      {weight: 2, colors: [grey, black], material: [metal, glass], size: [[70, 95], [70, 95]]}
  half plate: {weight: 2, colors: [white, blue], material: [ceramic], size: [[60, 80], [60, 80]]}

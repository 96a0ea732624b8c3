# Scenes laid out after the thesis' photographs of wooden blocks, for the generator.
# Sizes and centres are in pixels of a 640 x 480 image; angle in degrees.

figure23:
  description: >-
    Thesis Figure 23: six wooden blocks, three red, two blue, one green; three
    rectangles, two squares, one circle. The red square (the object asked for) is
    the only red square, so shape and colour single it out.
  style: {table: pine, light: [1.0, 0.25, 30.0], shadow: 0.14, noise: 2.0, blur: 0.6, jpeg: 90}
  blocks:
    - {shape: rectangle, color: red, center: [120, 110], size: [150, 64], angle: 10}
    - {shape: square, color: red, center: [330, 120], size: [90, 90], angle: 5}
    - {shape: rectangle, color: blue, center: [520, 120], size: [140, 60], angle: 80}
    - {shape: square, color: blue, center: [140, 330], size: [86, 86], angle: 20}
    - {shape: circle, color: green, center: [330, 340], size: [100, 100]}
    - {shape: rectangle, color: red, center: [510, 360], size: [160, 66], angle: -15}

figure26:
  description: >-
    Thesis Figure 26: eleven wooden blocks, two purple, one yellow, four green, one
    blue, three red; two circles, six rectangles, three squares. The green
    rectangle asked for is partly hidden under the blue square and the red circle.
  style: {table: oak, light: [1.0, 0.3, 200.0], shadow: 0.16, noise: 2.5, blur: 0.7, jpeg: 88}
  blocks:
    - {shape: rectangle, color: green, center: [320, 250], size: [170, 64], angle: 0}
    - {shape: square, color: blue, center: [250, 232], size: [84, 84], angle: 12}
    - {shape: circle, color: red, center: [400, 262], size: [90, 90]}
    - {shape: rectangle, color: green, center: [90, 80], size: [130, 56], angle: 15}
    - {shape: rectangle, color: green, center: [560, 80], size: [130, 54], angle: -20}
    - {shape: rectangle, color: green, center: [560, 410], size: [120, 52], angle: 75}
    - {shape: rectangle, color: purple, center: [300, 80], size: [140, 58], angle: 5}
    - {shape: rectangle, color: red, center: [90, 400], size: [136, 56], angle: -8}
    - {shape: square, color: purple, center: [330, 410], size: [82, 82], angle: 30}
    - {shape: square, color: red, center: [80, 240], size: [78, 78], angle: 0}
    - {shape: circle, color: yellow, center: [460, 110], size: [84, 84]}

# Colours and tables for the scene generator (`itr_engine.perception.generate`).
# Block colours are sRGB (0-255) variants per name, as painted wooden blocks look
# under a neutral light; one variant is drawn at random per block. They are chosen
# independently of the detector's palette (palette.yaml).
blocks:
  red:    [[196, 32, 38], [214, 48, 44], [178, 24, 36]]
  orange: [[238, 128, 28], [228, 108, 22], [246, 146, 40]]
  yellow: [[242, 208, 44], [250, 222, 70], [236, 196, 32]]
  green:  [[44, 150, 64], [32, 128, 84], [78, 166, 52]]
  blue:   [[32, 84, 186], [44, 112, 206], [26, 64, 158]]
  purple: [[118, 52, 158], [98, 42, 138], [138, 70, 170]]
  pink:   [[238, 124, 172], [230, 104, 158], [244, 150, 186]]
  brown:  [[116, 68, 36], [98, 58, 30], [132, 80, 44]]
  white:  [[240, 240, 234], [248, 246, 240]]
  grey:   [[92, 94, 96], [84, 84, 88], [100, 100, 104]]
  black:  [[28, 28, 30], [36, 34, 34]]

# Tables: a base colour and a texture. `grain` is the wood-grain amplitude (fraction
# of the brightness); 0 is a plain table.
tables:
  oak:      {color: [186, 158, 120], grain: 0.05}
  pine:     {color: [196, 172, 130], grain: 0.04}
  grey:     {color: [164, 164, 158], grain: 0.0}
  linen:    {color: [178, 170, 156], grain: 0.015}
  concrete: {color: [150, 150, 146], grain: 0.02}
  # second surfaces of photo-like scenes only (the other scenes keep their tables, seed by seed)
  walnut:   {color: [96, 66, 48], grain: 0.06, photo: true}     # dark: dark blocks on it are low contrast
  board:    {color: [222, 220, 212], grain: 0.01, photo: true}  # white: white blocks on it are low contrast

# Light as a photo gets it (photo-like scenes): linear-RGB gains of the illuminant as a
# camera leaves it after its own white balance (a tungsten bulb's cast is only partly
# taken out), daylight neutral.
illuminants:
  tungsten_2700k: [1.0, 0.67, 0.40]
  halogen_3500k: [1.0, 0.77, 0.62]
  daylight: [1.0, 1.0, 1.0]
  shade_7500k: [0.79, 0.84, 1.0]

# Sizes in pixels at 640 x 480 (scaled with the image): the side of a square, the
# short side of a rectangle (its long side is `aspect` times longer), the diameter
# of a circle, the side of an equilateral triangle.
sizes:
  square: [52, 110]
  rectangle: [42, 80]
  circle: [54, 112]
  triangle: [64, 126]
aspect: [1.6, 2.4]

# Where a Feature Congestion value stands: the values visual-clutter 1.0.7 gives for the
# reference images (tests/data/fc_reference/values.json), lowest first. `itr clutter` says
# which two an image falls between.
- {value: 1.248, image: 640x480_blank.png, what: a blank page}
- {value: 2.014, image: 640x480_rects3.png, what: three rectangles on white}
- {value: 2.261, image: lego_image_605.jpg, what: a few LEGO bricks on a wood floor}
- {value: 2.855, image: lego_image_277.jpg, what: LEGO bricks on a wood floor}
- {value: 3.313, image: 640x480_shapes40.png, what: forty coloured shapes on white}
- {value: 3.567, image: lego_image_14.jpg, what: a pile of LEGO bricks on a wood floor}
- {value: 3.725, image: lego_image_10.jpg, what: LEGO bricks on a board and a flower pot}
- {value: 19.739, image: 640x480_noise.png, what: random noise}

# Colour names for the `blocks` perception backend, as sRGB prototypes (0-255).
# Each name has a few prototypes (light, typical, dark); a measured colour, after the
# local lighting has been divided out, takes the name of its nearest prototype in
# CIE L*a*b* (D65), with lightness weighted by `lightness_weight` so shading matters less.
# Colours whose chroma is below `neutral_chroma` are named by lightness alone
# (`neutral` thresholds on L*), as white, grey or black.
#
# The prototypes are typical colour-name centroids (the xkcd colour survey and the
# CSS/X11 names), not the generator's colours, so the benchmark is not tuned on itself.
# LEGO's light colours and dark ones on real photos called for more (each an xkcd name's
# colour): azure and light blue (blue), maroon (red), reddish brown (brown), pink purple
# (pink), bluish purple (purple), evergreen (green: without a dark green, a dark-green brick at
L* 21 took the dark browns' name). A dark colour shows less chroma: below L* 50 the
# neutral bar falls with lightness, to half of it at L* 25 (a reddish-brown brick at
# L* 28, chroma 11, is brown, not grey).

lightness_weight: 0.45
# How far a colour is from a prototype: CIE94 (graphic arts: K1 0.045, K2 0.015), the prototype
# the reference, lightness weighed by lightness_weight. A chroma difference counts
# 1 / (1 + chroma * C) and a hue difference 1 / (1 + hue * C), C the prototype's chroma, so a
# dark or greyish colour is named by its hue; with plain distances in L*a*b* (both 0) the
# dark browns, the prototypes nearest the neutral axis, took every dark, weakly coloured blue
# and green (a navy at L* 18, chroma 20 was brown).
# Both 0 (plain distances) in the packaged palette: CIE94's (chroma 0.045, hue 0.015) named the
# dark blues and greens of the development photos right, but took the colour alternatives of
# the real photos' doubtful bricks (lego_image_605's grey tile: grey/blue/white), which the
# dialogue asks by (tests/perception/test_photo_fixes.py keeps the option working).
difference: {chroma: 0.0, hue: 0.0}
neutral_chroma: 16
# A colour name needs its hue: a prototype more than `hue_gate` degrees of hue (a*b*) away from
# a colour cannot name it (every hue has a prototype within about 40 degrees). Without it the
# near-neutral reddish brown [85, 55, 60] (chroma 14) was the nearest prototype of every dark
# weakly coloured colour of any hue: a LEGO black (L* 16, chroma 9, hue 250, bluish) and a dark
# navy (L* 7, hue 293) were "brown".
hue_gate: 60
# Below L* `dark_axis` the neutral axis is a prototype too: a dark colour whose chroma (scaled
# as the bar below is: doubled at L* 25) is less than its distance to the nearest prototype of
# its hue is black or grey; so a bluish black is black, not the navy of its hue, and the
# reddish-brown brick (L* 25, chroma 12, next to a brown prototype) and the dark-green one
# (L* 21, chroma 11) keep their names.
dark_axis: 50
neutral:
  white: 78      # L* at or above: white
  black: 26      # L* below: black; between: grey

prototypes:
  red:    [[229, 0, 0], [200, 30, 40], [160, 20, 30], [255, 60, 60], [110, 25, 35]]
  orange: [[249, 115, 6], [255, 140, 0], [230, 100, 30], [255, 165, 60]]
  yellow: [[255, 255, 20], [255, 215, 0], [240, 200, 40], [250, 235, 110]]
  green:  [[21, 176, 26], [34, 139, 34], [60, 180, 75], [0, 120, 70], [120, 200, 60], [5, 71, 42]]
  blue:   [[3, 67, 223], [30, 100, 200], [0, 0, 180], [70, 130, 230], [20, 50, 130], [40, 200, 250], [140, 195, 235]]
  purple: [[126, 30, 156], [128, 0, 128], [150, 80, 190], [90, 30, 120], [90, 60, 200]]
  pink:   [[255, 129, 192], [255, 105, 180], [240, 130, 170], [255, 170, 200], [215, 120, 215]]
  brown:  [[101, 55, 0], [139, 69, 19], [120, 75, 40], [90, 50, 25], [85, 55, 60]]
  white:  [[255, 255, 255]]
  grey:   [[146, 149, 145]]
  black:  [[0, 0, 0]]

# Lights a photo may have been taken under: blackbodies along the Planckian locus, from a
# candle-warm bulb to open shade, as linear-RGB gains relative to daylight (6504 K); a camera's
# own white balance leaves part of a cast, which reads as a temperature nearer daylight. Each
# light is weighed by how far it is from daylight, how well it explains the image's brightest
# pixels and how well it makes the objects look like named colours (perception/lights.py);
# a colour's name is the likeliest over them, and the names it takes under the likely lights
# are its alternatives ("white 0.55 / brown 0.45" for a white brick when the light is unsure).
lights:
  kelvin: [2500, 12000]   # the range, sampled evenly in mired
  steps: 41
  daylight_share: 0.5     # prior: daylight itself (most photos are white-balanced for their light)
  spread_mired: 100       # prior: how the rest is spread, by distance from daylight (one sigma)
  fit_sigma: 5            # CIE delta E: how closely a colour under the right light looks like its name
  fit_cap: 10             # delta E: an object no light explains (an odd colour) counts at most this much
  # a dim photo is brightened until its brightest pixels (99th percentile, brightest channel) are
  # this light (linear; sRGB 238), at most `most` times: lightness is anchored to the brightest
  # region of a scene (perception/lights.py), or an under-exposed white reads grey, a yellow brown
  exposure: {white: 0.85, most: 2.0}
illuminant_spread: 1.0    # how far (natural-log gains) the brightest pixels' cast may be from a light's
least_alternative: 0.1    # names less likely than this are left out

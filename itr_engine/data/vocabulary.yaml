# Words itr_engine understands, by meaning. Canonical names come first in each
# list's key; the list holds synonyms (lower case, one or more words). Misspellings
# are handled by fuzzy matching against every word here, so they are not listed.
# Answers are lower-cased, stripped of punctuation and of the filler words below
# before they are matched.

shapes:
  circle: [circle, circles, circular, round, disc, disk, ball, ring, dot, oval, cylinder]
  square: [square, squares, cube, cubes, box, squared]
  rectangle: [rectangle, rectangles, rectangular, oblong, brick, bar, block]
  triangle: [triangle, triangles, triangular, wedge, pyramid]

colors:
  red: [red, scarlet, crimson, maroon]
  orange: [orange, amber, tangerine]
  yellow: [yellow, gold, golden, lemon]
  green: [green, lime, olive, emerald]
  blue: [blue, navy, azure, cyan, turquoise, teal]
  purple: [purple, violet, lilac, lavender, magenta, mauve, indigo]
  pink: [pink, rose, salmon]
  brown: [brown, tan, beige, chocolate]
  white: [white, cream, ivory]
  grey: [grey, gray, silver]
  black: [black, ebony, jet]

yes: [yes, y, yep, yeah, yup, ya, yea, aye, correct, affirmative, sure, ok, okay,
      indeed, true, "that is it", "thats it", "this is it", "it is", "of course",
      "right one", "that one", "this one", "got it", "exactly"]
no: [no, n, nope, nah, "not it", "not this", "not that", wrong, incorrect, negative,
     false, "it is not", "isnt", "not really", "no way", other]

# Location words: each side and the yes/no meaning it has for a question about
# the named half ("Is it on the left?": "left" is yes, "right" is no).
sides:
  left: [left, leftmost, "left side", "left hand"]
  right: [right, rightmost, "right side", "right hand"]
  top: [top, upper, up, above, higher, "top side"]
  bottom: [bottom, lower, down, below, "bottom side", beneath]
opposite: {left: right, right: left, top: bottom, bottom: top}

# Answers that work at any question.
commands:
  repeat: [repeat, again, "say again", "what", "pardon", "come again"]
  back: [back, "go back", previous]
  quit: [quit, exit, stop, cancel, "give up", bye, goodbye]
  help: [help, "what can i say", "what can i say now", "what do i say", "what are my options", options]
  workload: ["how hard is it", "how hard", "how difficult is it", "how many questions"]
  start_over: ["start over", "start again", "begin again", "from the start", "from the beginning", restart,
               "start from scratch", "lets start over", "can we start over"]

# Number words, for menus and numbered choices ("two", "the second").
numbers:
  "1": [one, first, "1st"]
  "2": [two, second, "2nd"]
  "3": [three, third, "3rd"]
  "4": [four, fourth, "4th"]
  "5": [five, fifth, "5th"]
  "6": [six, sixth, "6th"]
  "7": [seven, seventh, "7th"]
  "8": [eight, eighth, "8th"]
  "9": [nine, ninth, "9th"]

# Menu keys with a fixed meaning (IVR convention: 0 repeats, * goes back).
menu_keys:
  "0": repeat
  "*": back

# Removed from an answer before matching ("the red one" -> "red").
filler: [the, a, an, one, ones, it, its, is, was, i, think, thing, object, item,
         please, colour, color, shape, of, on, in, at, hmm, um, uh, well, maybe,
         probably, mmm, looks, like, kind, sort, to, me, my, which, with, just,
         so, im, guess, believe, say, would, id,
         # requests and small words a person wraps a description in ("can you pass me the
         # knife"); listed, so that no near spelling makes them a value ("can" is not "cyan")
         can, could, you, get, have, pass, give, bring, want, need, will, hand, fetch, grab,
         find, take, that, this, there, here, also, now, sorry, meant, mean, actually, corner,
         thats, theres, lets, us, we, please, want, wanted, looking, for, from, oh, ah, yeah]

# Position words for describing where an object is (3 x 3 grid of the image).
positions:
  rows: [top, middle, bottom]
  columns: [left, centre, right]
  centre: centre

# Attributes a policy may ask about, in the order it tries them (a tie in information
# goes to the earlier: "what kind of thing" before "what colour"). An attribute not
# listed comes after these, alphabetically.
attributes: [category, shape, color, size, material, pattern]

# Words for the values of open attributes (a detector's categories, materials): each
# value with its plural (second, for a noun) and the words people use for exactly that
# thing. A value not listed is understood as itself and its plural (+s, +es). Near-synonyms such as
# cup/mug, glass/tumbler or pan/skillet are *not* merged here: a flow's `vocabulary:`
# (or a deployment's) says so where it holds.
values:
  category:
    mug: [mug, mugs]
    cup: [cup, cups]
    plate: [plate, plates]
    half plate: [half plate, half plates, side plate, side plates]
    bowl: [bowl, bowls]
    glass: [glass, glasses]
    fork: [fork, forks]
    knife: [knife, knives]
    spoon: [spoon, spoons]
    spatula: [spatula, spatulas]
    utensil: [utensil, utensils]
    pan: [pan, pans, frying pan, frying pans]
    pot: [pot, pots]
    tall pot: [tall pot, tall pots, stockpot, stock pot]
    lid: [lid, lids]
    kettle: [kettle, kettles]
    strainer: [strainer, strainers, sieve, colander]
    napkin: [napkin, napkins, serviette, serviettes]
    bottle: [bottle, bottles]
    wine glass: [wine glass, wine glasses]
    banana: [banana, bananas]
    apple: [apple, apples]
    orange: [orange, oranges]
    book: [book, books]
    remote: [remote, remotes, remote control, tv remote]
    cell phone: [cell phone, cell phones, phone, mobile, mobile phone, smartphone]
    scissors: [scissors, pair of scissors]
    toothbrush: [toothbrush, toothbrushes]
    vase: [vase, vases]
    keyboard: [keyboard, keyboards]
    mouse: [mouse, computer mouse]
  size:
    small: [small, smaller, smallest, little, tiny]
    medium: [medium, middle sized, mid sized, average]
    large: [large, big, bigger, biggest, larger, largest, huge]
  material:
    metal: [metal, metallic, steel, stainless, aluminium, aluminum]
    ceramic: [ceramic, porcelain, china, stoneware]
    glass: [glass, glassy]
    plastic: [plastic]
    wood: [wood, wooden]
    paper: [paper, cardboard]
    cloth: [cloth, fabric, cotton, linen]

# How people refer to an object in one breath ("the red mug next to the plate", "the
# second fork from the left"): itr_engine.reference reads these. A relation's words put
# what follows them on the landmark; a negation's the value after it on what is not
# meant; a table seen from the robot has its back at the top of the image.
references:
  relations:
    next_to: [next to, beside, by the, alongside, near, close to, nearest to, nearest the, closest to]
    left_of: [left of, to the left of]
    right_of: [right of, to the right of]
    above: [above, behind, over]
    below: [below, under, underneath, beneath, in front of]
    between: [between, in between]
  negations: [not, isnt, arent, neither, nor, except, other than, apart from, anything but, any but, none of]
  sides:
    left: [left, left hand, left side]
    right: [right, right hand, right side]
    top: [top, back, far side, at the back, upper]
    bottom: [bottom, front, near side, at the front, lower]
    middle: [middle, centre, center, central]
  extremes:
    left: [leftmost, far left, furthest left, most left]
    right: [rightmost, far right, furthest right, most right]
    top: [topmost, furthest back, farthest]
    bottom: [bottommost, furthest forward, closest to me, nearest to me]
  ordinal_sides: {left: [from the left, from left], right: [from the right, from right]}
  last: [last]
  superlatives: {large: [biggest, largest, bigger, larger], small: [smallest, tiniest, smaller, littlest]}
  others: [other, another, different]
  # "the second mug": an ordinal counts from the left unless a side is named
  ordinals:
    "1": [first, 1st]
    "2": [second, 2nd]
    "3": [third, 3rd]
    "4": [fourth, 4th]
    "5": [fifth, 5th]
    "6": [sixth, 6th]
    "7": [seventh, 7th]
    "8": [eighth, 8th]
    "9": [ninth, 9th]
  conjunctions: {and: [and], or: [or, nor]}
  # whether an adjective follows its noun ("la taza roja"): a negation before both then denies
  # the adjective ("ni la taza roja": a mug, not the red one)
  noun_first: false
  # words before a noun: an unknown word after one names a thing ("a teapot")
  articles: [a, an, the, some, any]

# Fuzzy matching: a word within this similarity (0-100, rapidfuzz ratio) of a
# known word is taken for it; shorter words need to be nearer.
fuzzy:
  cutoff: 75
  min_length: 3

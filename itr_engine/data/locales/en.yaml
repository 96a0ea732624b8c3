# English: vocabulary.yaml holds the words answers are read with; `say` is how the
# engine names things (descriptions, lists, sides), laid out as in the other locales.
# A noun not listed is the value itself, its plural vocabulary.yaml's (else +s / +es).
say:
  article: {m: the, f: the, mp: the, fp: the}
  describe: "{article} {adjective} {noun} at {position}"
  what: "{adjective} {noun}"
  counted: "{n} {adjective} {noun}"
  object: [object, objects, m]
  # the plural of a name no noun here gives (a detector's own label): the first [ending,
  # replacement] whose ending the word has ("box" -> "boxes")
  plural: [[s, ses], [x, xes], [ch, ches], [sh, shes], ["", s]]
  nouns: {}
  adjectives: {}
  positions:
    top left: top left
    top: top
    top right: top right
    middle left: middle left
    centre: centre
    middle right: middle right
    bottom left: bottom left
    bottom: bottom
    bottom right: bottom right
  sides: {left: left, right: right, top: top, bottom: bottom}
  where: {left: on the left, right: on the right, top: at the top, bottom: at the bottom, middle: in the middle}
  # told apart, when two options would read the same ("the grey fork at centre, further left")
  apart: {left: further left, right: further right, top: further back, bottom: further forward, between: in between}
  words: {yes: "yes", no: "no", none: none, and: and, or: "or",
          nothing: nothing, menu_repeat: "0 repeats", menu_back: "* goes back"}
  # words that agree with what a prompt is about ({this}: the object shown; {it}, {one},
  # {which}, {none}: the candidates; {which} begins a question), [masculine, feminine]
  agree: {this: [this, this], it: [it, it], one: [one of the, one of the], which: [Which one, Which one],
          none: [none, none]}

# What a category level says in words beyond Table 6's (data/categories.yaml has those, in
# English, and a calibrated categories file may give its own): what it says of one object
# (it is easy or hard to single out: `object`, read before `single_out`), and every word in the
# other languages (Categories.category(level, locale)); what a locale leaves out stays English.
# A scene (la scène, la escena) is feminine.
objects:
  1: very easy
  2: easy
  3: not so easy
  4: hard
  5: very hard
single_out: "to single out"
locales:
  fr:
    single_out: "à distinguer"
    levels:
      1: {words: Pas encombrée, object: très facile}
      2: {words: Moyennement encombrée, object: facile}
      3: {words: Très encombrée, object: moins facile}
      4: {words: "Très, très encombrée", object: difficile}
      5: {words: Extrêmement encombrée, object: très difficile}
  es:
    single_out: "de distinguir"
    levels:
      1: {words: Nada recargada, object: muy fácil}
      2: {words: Algo recargada, object: fácil}
      3: {words: Muy recargada, object: menos fácil}
      4: {words: "Muy, muy recargada", object: difícil}
      5: {words: Extremadamente recargada, object: muy difícil}

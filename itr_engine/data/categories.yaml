# What each clutter category means to a person: Table 6's words (for a scene: it is
# cluttered), what the category says of one object (it is easy or hard to single out:
# `object`, read after "to single out"), a colour from green to red for the TUI and
# drawings, and the questions to expect (Table 11's NOQ ranges; Table 12 pairs workload
# category k with NOQ category k).
categories:
  1: {words: Not Cluttered, object: very easy, short: easy, color: "#2e9e44", questions: "1-2"}
  2: {words: Moderately Cluttered, object: easy, short: moderate, color: "#9ccc3c", questions: "3-4"}
  3: {words: Very Cluttered, object: not so easy, short: harder, color: "#f2c12e", questions: "5-6"}
  4: {words: "Very, Very Cluttered", object: hard, short: hard, color: "#f07f22", questions: "7-8"}
  5: {words: Extremely Cluttered, object: very hard, short: "very hard (it may not be found)", color: "#d7301f",
      questions: "9 or more"}
# how the object words are read ("hard to single out"), in each language
single_out: "to single out"
# the questions are what the thesis' own method needed (Table 11); a flow of ours may need fewer
sentence: "{short}: {questions} questions with the thesis' method"
# The words in other languages (category(level, locale)); what a locale leaves out stays English.
# A scene (la scène, la escena) is feminine.
locales:
  fr:
    single_out: "à distinguer"
    categories:
      1: {words: Pas encombrée, object: très facile}
      2: {words: Moyennement encombrée, object: facile}
      3: {words: Très encombrée, object: moins facile}
      4: {words: "Très, très encombrée", object: difficile}
      5: {words: Extrêmement encombrée, object: très difficile}
  es:
    single_out: "de distinguir"
    categories:
      1: {words: Nada recargada, object: muy fácil}
      2: {words: Algo recargada, object: fácil}
      3: {words: Muy recargada, object: menos fácil}
      4: {words: "Muy, muy recargada", object: difícil}
      5: {words: Extremadamente recargada, object: muy difícil}

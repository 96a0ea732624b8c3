# Spanish. `understand`: the words answers are read with, laid out as vocabulary.yaml
# (they come before the English ones, which stay understood: people mix). The nouns and
# adjectives of `say` are understood too, in every form given. `say`: how the engine
# names things (descriptions, lists, sides), with gender and number.
understand:
  shapes:
    circle: [redondo, redonda, redondos, redondas, circular, circulares, disco, bola, anillo, cilindro]
    square: [cubo, caja]
    rectangle: [rectangular, rectangulares, ladrillo, barra, bloque]
    triangle: [triangular, triangulares, pirámide, cuña]
  colors:
    red: [granate, carmesí, escarlata]
    orange: [anaranjado, anaranjada]
    yellow: [dorado, dorada]
    blue: [celeste, turquesa, marino]
    purple: [violeta, lila, malva, púrpura, morada]
    pink: [rosado, rosada, fucsia]
    brown: [café, beige, madera]
    grey: [plateado, plateada, plata]
  yes: [sí, si, claro, vale, correcto, exacto, eso es, ese es, esa es, es ese, es esa, así es, de acuerdo, efectivamente, ajá]
  no: [no, nop, ninguno, ninguna, incorrecto, ese no, esa no, no es, para nada, otro, otra]
  sides:
    left: [izquierda, izquierdo, a la izquierda]
    right: [derecha, derecho, a la derecha]
    top: [arriba, encima, superior, al fondo]
    bottom: [abajo, debajo, inferior, delante]
  commands:
    repeat: [repite, repetir, otra vez, cómo, perdón, qué]
    back: [atrás, volver, anterior]
    quit: [salir, terminar, parar, cancelar, adiós, déjalo]
    help: [ayuda, qué puedo decir, opciones]
    workload: [es difícil, qué tan difícil es, cuántas preguntas]
    start_over: [empezar de nuevo, volver a empezar, desde el principio, empecemos de nuevo, reiniciar]
  numbers:
    "1": [uno, una, primero, primera, primer, 1º, 1ª]
    "2": [dos, segundo, segunda, 2º, 2ª]
    "3": [tres, tercero, tercera, tercer, 3º, 3ª]
    "4": [cuatro, cuarto, cuarta, 4º, 4ª]
    "5": [cinco, quinto, quinta, 5º, 5ª]
    "6": [seis, sexto, sexta, 6º, 6ª]
    "7": [siete, séptimo, séptima, 7º, 7ª]
    "8": [ocho, octavo, octava, 8º, 8ª]
    "9": [nueve, noveno, novena, 9º, 9ª]
  filler: [el, la, los, las, lo, un, una, unos, unas, de, del, al, a, es, esta, está, este, eso, ese, esa,
           que, por, favor, me, mi, puedes, podrías, puede, podría, traer, tráeme, traerme, trae, dame, darme,
           pasa, pásame, quiero, quisiera, busco, necesito, creo, yo, pues, bueno, cosa, objeto, color, forma,
           en, hmm, eh, perdona, perdón, quería, decir, quise, digo, mejor, hay, esquina, traes, pasas, tú, pero,
           bla, blah, hola]  # "bla, bla" and a greeting say nothing (one letter from "bola")
  values:
    size:
      small: [pequeño, pequeña, pequeños, pequeñas, chico, chica, chiquito, chiquita, diminuto]
      medium: [mediano, mediana, medianos, medianas]
      large: [grande, grandes, enorme, gran]
    material:
      metal: [metálico, metálica, acero, aluminio]
      ceramic: [cerámica, porcelana, loza]
      glass: [vidrio, cristal]
      plastic: [plástico]
      wood: [madera]
      paper: [papel, cartón]
      cloth: [tela, trapo, algodón]
  references:
    relations:
      next_to: [al lado de, al lado del, junto a, junto al, cerca de, cerca del, pegado a, pegada a, pegado al, pegada al]
      left_of: [a la izquierda de, a la izquierda del]
      right_of: [a la derecha de, a la derecha del]
      above: [encima de, encima del, detrás de, detrás del, sobre]
      below: [debajo de, debajo del, delante de, delante del, bajo]
      between: [entre]
    negations: [no, ni, excepto, salvo, menos, que no sea, cualquiera menos, ninguno de, ninguna de]
    sides:
      left: [izquierda, izquierdo]
      right: [derecha, derecho]
      top: [arriba, fondo, al fondo, detrás, atrás, lejos]
      bottom: [abajo, delante, adelante, cerca de mí]
      middle: [medio, centro, central, en medio]
    extremes:
      left: [más a la izquierda, de más a la izquierda]
      right: [más a la derecha, de más a la derecha]
      top: [más al fondo, más arriba, más lejos]
      bottom: [más cerca, más abajo, más cercano, más cercana]
    ordinal_sides: {left: [desde la izquierda, por la izquierda, empezando por la izquierda],
                    right: [desde la derecha, por la derecha, empezando por la derecha]}
    last: [último, última]
    superlatives: {large: [más grande, más grandes, mayor], small: [más pequeño, más pequeña, menor, más chico, más chica]}
    others: [otro, otra, otros, otras]
    ordinals:
      "1": [primero, primera, primer]
      "2": [segundo, segunda]
      "3": [tercero, tercera, tercer]
      "4": [cuarto, cuarta]
      "5": [quinto, quinta]
    conjunctions: {and: [y, e], or: [o, u, ni]}
    noun_first: true
    articles: [el, la, los, las, un, una, unos, unas]

say:
  article: {m: el, f: la, mp: los, fp: las}
  describe: "{article} {noun} {adjective} {position}"
  what: "{noun} {adjective}"
  counted: "{n} {noun} {adjective}"
  object: [objeto, objetos, m]
  # the plural of a name no noun here gives (a detector's own label): the first [ending,
  # replacement] whose ending the word has ("lápiz" -> "lápices", "tenedor" -> "tenedores")
  plural: [[z, ces], [a, as], [e, es], [i, is], [o, os], [u, us], [á, ás], [é, és], [ó, ós], [s, s], [x, x], ["", es]]
  nouns:
    shape:
      circle: [círculo, círculos, m]
      square: [cuadrado, cuadrados, m]
      rectangle: [rectángulo, rectángulos, m]
      triangle: [triángulo, triángulos, m]
    category:
      mug: [taza, tazas, f]
      cup: [tacita, tacitas, f]
      plate: [plato, platos, m]
      half plate: [platillo, platillos, m]
      bowl: [cuenco, cuencos, m]
      glass: [vaso, vasos, m]
      fork: [tenedor, tenedores, m]
      knife: [cuchillo, cuchillos, m]
      spoon: [cuchara, cucharas, f]
      spatula: [espátula, espátulas, f]
      utensil: [utensilio, utensilios, m]
      pan: [sartén, sartenes, f]
      pot: [olla, ollas, f]
      tall pot: [olla alta, ollas altas, f]
      lid: [tapa, tapas, f]
      kettle: [hervidor, hervidores, m]
      strainer: [colador, coladores, m]
      napkin: [servilleta, servilletas, f]
      bottle: [botella, botellas, f]
      wine glass: [copa, copas, f]
      banana: [plátano, plátanos, m]
      apple: [manzana, manzanas, f]
      book: [libro, libros, m]
      orange: [naranja, naranjas, f]
      remote: [mando, mandos, m]
      cell phone: [móvil, móviles, m]
      scissors: [tijeras, tijeras, f]
      toothbrush: [cepillo de dientes, cepillos de dientes, m]
      vase: [jarrón, jarrones, m]
      keyboard: [teclado, teclados, m]
      mouse: [ratón, ratones, m]
  # adjectives: [masculine, feminine, masculine plural, feminine plural]
  adjectives:
    color:
      red: [rojo, roja, rojos, rojas]
      orange: [naranja, naranja, naranjas, naranjas]
      yellow: [amarillo, amarilla, amarillos, amarillas]
      green: [verde, verde, verdes, verdes]
      blue: [azul, azul, azules, azules]
      purple: [morado, morada, morados, moradas]
      pink: [rosa, rosa, rosas, rosas]
      brown: [marrón, marrón, marrones, marrones]
      white: [blanco, blanca, blancos, blancas]
      grey: [gris, gris, grises, grises]
      black: [negro, negra, negros, negras]
  # where an object is (3 x 3 grid of the image), and "on the left" for a location question
  positions:
    top left: arriba a la izquierda
    top: arriba en el centro
    top right: arriba a la derecha
    middle left: a la izquierda
    centre: en el centro
    middle right: a la derecha
    bottom left: abajo a la izquierda
    bottom: abajo en el centro
    bottom right: abajo a la derecha
  sides: {left: izquierda, right: derecha, top: arriba, bottom: abajo}
  where: {left: a la izquierda, right: a la derecha, top: arriba, bottom: abajo, middle: en el medio}
  apart: {left: más a la izquierda, right: más a la derecha, top: más al fondo, bottom: más adelante, between: en medio}
  words: {yes: sí, no: "no", none: ninguno, and: "y", or: "o",
          nothing: nada, menu_repeat: "0 repite", menu_back: "* vuelve atrás"}
  # words that agree with what a prompt is about ({this}: the object shown; {it}, {one},
  # {which}, {none}: the candidates; {which} begins a question), [masculine, feminine]
  agree: {this: [este, esta], it: [él, ella], one: [uno de los, una de las], which: [Cuál, Cuál],
          none: [ninguno, ninguna]}

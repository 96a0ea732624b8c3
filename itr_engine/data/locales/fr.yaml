# French. `understand`: the words answers are read with, laid out as vocabulary.yaml
# (they come before the English ones, which stay understood: people mix). The nouns and
# adjectives of `say` are understood too, in every form given. `say`: how the engine
# names things (descriptions, lists, sides), with gender and number. An apostrophe before
# a vowel splits a word ("l'assiette" is "l assiette").
understand:
  shapes:
    circle: [rond, ronde, ronds, rondes, circulaire, circulaires, disque, boule, anneau, cylindre]
    square: [cube, boîte, carrée, carrées]
    rectangle: [rectangulaire, rectangulaires, brique, barre, bloc]
    triangle: [triangulaire, triangulaires, pyramide]
  colors:
    red: [bordeaux, écarlate, cramoisi]
    yellow: [doré, dorée]
    blue: [turquoise, cyan, marine, bleu ciel]
    purple: [mauve, lilas, pourpre, lavande]
    brown: [brun, brune, beige, bois]
    grey: [argenté, argentée, argent]
  yes: [oui, ouais, exact, exactement, correct, bien sûr, daccord, "d accord", cest ça, "c est ça", cest elle, cest lui,
        "c est lui", "c est elle", tout à fait, voilà, ok]
  no: [non, aucun, aucune, pas ça, "pas celui ci", "pas celle ci", "ce n est pas ça", faux, incorrect, autre, pas du tout]
  sides:
    left: [gauche, à gauche]
    right: [droite, à droite]
    top: [haut, en haut, au fond, supérieur]
    bottom: [bas, en bas, devant, inférieur]
  commands:
    repeat: [répète, répéter, répétez, encore, pardon, comment, quoi]
    back: [retour, revenir, précédent]
    quit: [quitter, arrêter, arrête, annuler, au revoir, stop]
    help: [aide, aidez moi, "que puis je dire", options]
    workload: ["c est difficile", "est ce difficile", "c est dur", "combien de questions"]
    start_over: [recommencer, on recommence, recommençons, depuis le début, "reprendre du début"]
  numbers:
    "1": [un, une, premier, première, 1er, 1re, 1ère]
    "2": [deux, deuxième, second, seconde, 2e, 2ème, 2nd, 2nde]
    "3": [trois, troisième, 3e, 3ème]
    "4": [quatre, quatrième, 4e]
    "5": [cinq, cinquième, 5e]
    "6": [six, sixième, 6e]
    "7": [sept, septième, 7e]
    "8": [huit, huitième, 8e]
    "9": [neuf, neuvième, 9e]
  filler: [le, la, les, l, un, une, des, de, du, d, est, c, ce, cest, il, elle, je, j, me, m, moi, svp, stp, plaît,
           plait, sil, te, vous, voudrais, veux, peux, pourrais, pouvez, pourriez, apporter, apporte, apportez,
           donne, donner, donnez, passe, passer, cherche, besoin, ai, jai, pense, crois, euh, hum, bon, ben, alors,
           chose, objet, truc, couleur, forme, en, celui, celle, ci, là, qui, voulais, dire, plutôt, y, a,
           s, n, qu, t, tu, peux, coin, désolé, mais]
  values:
    size:
      small: [petit, petite, petits, petites, minuscule]
      medium: [moyen, moyenne, moyens, moyennes]
      large: [grand, grande, grands, grandes, gros, grosse, énorme]
    material:
      metal: [métal, métallique, acier, inox, aluminium]
      ceramic: [céramique, porcelaine, faïence]
      glass: [verre]
      plastic: [plastique]
      wood: [bois]
      paper: [papier, carton]
      cloth: [tissu, chiffon, coton]
  references:
    relations:
      next_to: [à côté de, à côté du, à côté des, près de, près du, contre, auprès de]
      left_of: [à gauche de, à gauche du]
      right_of: [à droite de, à droite du]
      above: [au dessus de, au dessus du, derrière, sur]
      below: [en dessous de, en dessous du, au dessous de, sous, devant]
      between: [entre]
    negations: [pas, ni, sauf, excepté, à part, autre que, nimporte lequel sauf, "n importe lequel sauf", aucun des]
    sides:
      left: [gauche]
      right: [droite]
      top: [haut, en haut, au fond, fond, loin]
      bottom: [bas, en bas, devant, près de moi]
      middle: [milieu, centre, central, au milieu]
    extremes:
      left: [le plus à gauche, la plus à gauche, tout à gauche]
      right: [le plus à droite, la plus à droite, tout à droite]
      top: [le plus au fond, la plus au fond, tout au fond, le plus loin, la plus loin]
      bottom: [le plus près, la plus près, le plus proche, la plus proche]
    ordinal_sides: {left: [en partant de la gauche, depuis la gauche, à partir de la gauche, de gauche],
                    right: [en partant de la droite, depuis la droite, à partir de la droite, de droite]}
    last: [dernier, dernière]
    superlatives: {large: [le plus grand, la plus grande, plus grand, plus grande, le plus gros, la plus grosse],
                   small: [le plus petit, la plus petite, plus petit, plus petite]}
    others: [autre, autres]
    ordinals:
      "1": [premier, première, 1er, 1re]
      "2": [deuxième, second, seconde, 2e]
      "3": [troisième, 3e]
      "4": [quatrième, 4e]
      "5": [cinquième, 5e]
    conjunctions: {and: [et], or: [ou, ni]}
    noun_first: true
    articles: [le, la, les, l, un, une, des, du]

say:
  article: {m: le, f: la, mp: les, fp: les, elided: "l'"}
  describe: "{article} {noun} {adjective} {position}"
  what: "{noun} {adjective}"
  counted: "{n} {noun} {adjective}"
  object: [objet, objets, m]
  # the plural of a name no noun here gives (a detector's own label): the first [ending,
  # replacement] whose ending the word has ("gâteau" -> "gâteaux", "verre" -> "verres")
  plural: [[s, s], [x, x], [z, z], [au, aux], [eu, eux], ["", s]]
  nouns:
    shape:
      circle: [cercle, cercles, m]
      square: [carré, carrés, m]
      rectangle: [rectangle, rectangles, m]
      triangle: [triangle, triangles, m]
    category:
      mug: [tasse, tasses, f]
      cup: [tasse à thé, tasses à thé, f]
      plate: [assiette, assiettes, f]
      half plate: [soucoupe, soucoupes, f]
      bowl: [bol, bols, m]
      glass: [verre, verres, m]
      fork: [fourchette, fourchettes, f]
      knife: [couteau, couteaux, m]
      spoon: [cuillère, cuillères, f]
      spatula: [spatule, spatules, f]
      utensil: [ustensile, ustensiles, m]
      pan: [poêle, poêles, f]
      pot: [casserole, casseroles, f]
      tall pot: [marmite, marmites, f]
      lid: [couvercle, couvercles, m]
      kettle: [bouilloire, bouilloires, f]
      strainer: [passoire, passoires, f]
      napkin: [serviette, serviettes, f]
      bottle: [bouteille, bouteilles, f]
      wine glass: [verre à vin, verres à vin, m]
      banana: [banane, bananes, f]
      apple: [pomme, pommes, f]
      book: [livre, livres, m]
      orange: [orange, oranges, f]
      remote: [télécommande, télécommandes, f]
      cell phone: [téléphone, téléphones, m]
      scissors: [ciseaux, ciseaux, m]
      toothbrush: [brosse à dents, brosses à dents, f]
      vase: [vase, vases, m]
      keyboard: [clavier, claviers, m]
      mouse: [souris, souris, f]
  # adjectives: [masculine, feminine, masculine plural, feminine plural]
  adjectives:
    color:
      red: [rouge, rouge, rouges, rouges]
      orange: [orange, orange, orange, orange]
      yellow: [jaune, jaune, jaunes, jaunes]
      green: [vert, verte, verts, vertes]
      blue: [bleu, bleue, bleus, bleues]
      purple: [violet, violette, violets, violettes]
      pink: [rose, rose, roses, roses]
      brown: [marron, marron, marron, marron]
      white: [blanc, blanche, blancs, blanches]
      grey: [gris, grise, gris, grises]
      black: [noir, noire, noirs, noires]
  positions:
    top left: en haut à gauche
    top: en haut au centre
    top right: en haut à droite
    middle left: à gauche
    centre: au centre
    middle right: à droite
    bottom left: en bas à gauche
    bottom: en bas au centre
    bottom right: en bas à droite
  sides: {left: gauche, right: droite, top: haut, bottom: bas}
  where: {left: à gauche, right: à droite, top: en haut, bottom: en bas, middle: au milieu}
  apart: {left: plus à gauche, right: plus à droite, top: plus au fond, bottom: plus devant, between: au milieu}
  words: {yes: oui, no: non, none: aucun, and: et, or: "ou",
          nothing: rien, menu_repeat: "0 répète", menu_back: "* revient en arrière"}
  # words that agree with what a prompt is about ({this}: the object shown; {it}, {one},
  # {which}, {none}: the candidates; {which} begins a question), [masculine, feminine]
  agree: {this: [celui-ci, celle-ci], it: [il, elle], one: [l'un des, l'une des], which: [Lequel, Laquelle],
          none: [aucun, aucune]}

# Templates for the generated part of the reference corpus (itr_engine.bench.corpus), per
# locale and construction. Placeholders: {the} the target's article, {noun} its noun, {adj}
# its colour (agreeing with the noun), {art} {bare} the article never elided and the noun
# alone ("la première assiette"), {other} a colour it is not, {where} a side phrase,
# {nth} an ordinal (agreeing), {from} the side counted from, {big}/{small} a superlative,
# {lof} {lnoun} {ladj} the landmark's ({lof}: "the"; "del", "de la"; "du", "de l'"). A template is used only where a plain definition
# of the construction (itr_engine.bench.corpus) makes the target the only object meant.
en:
  attributes: ["{the} {adj} {noun}", "could you bring me {the} {adj} {noun} please", "I'd like {the} {adj} {noun}",
               "{adj} {noun}", "can I have {the} {adj} {noun}", "it's {the} {adj} {noun}",
               "{noun}, the {adj} one", "uh, the {adj} {noun} I think", "the {adj} one, a {noun}",
               "hmm the {adj} {noun}, please", "a {adj} {noun}"]
  category: ["{the} {noun}", "the {noun} please", "could you get me the {noun}"]
  location: ["{the} {noun} {where}", "the {noun} {where} please", "I want the {noun} {where}",
             "the {noun}, the one {where}", "{where}, the {noun}"]
  ordinal: ["{the} {nth} {noun} from the {from}", "the {nth} {noun} from the {from} please"]
  size: ["{the} {big} {noun}", "{the} {small} {noun}"]
  relation: ["{the} {noun} next to {lof} {ladj} {lnoun}", "{the} {noun} near {lof} {ladj} {lnoun}",
             "the {noun} beside {lof} {ladj} {lnoun}"]
  negation: ["{the} {noun} that is not {other}", "the {noun} that isn't {other}", "not the {other} {noun}",
             "the {noun}, not the {other} one", "a {noun} that's not {other}"]
  correction: "no, I meant the {adj} one"
  words:
    where: {left: [on the left, on the left hand side], right: [on the right, to the right],
            top: [at the back, at the top], bottom: [at the front, nearest to me]}
    from: {left: left, right: right}
    nth: {m: [first, second, third, fourth, fifth], f: [first, second, third, fourth, fifth]}
    big: {m: biggest, f: largest}
    small: {m: smallest, f: smallest}
    of: {m: the, f: the}
es:
  attributes: ["{the} {noun} {adj}", "¿me traes {the} {noun} {adj}, por favor?", "quiero {the} {noun} {adj}",
               "{noun} {adj}", "{the} {noun}, {the} {adj}", "pues {the} {noun} {adj}, creo"]
  category: ["{the} {noun}", "{the} {noun}, por favor", "dame {the} {noun}"]
  location: ["{the} {noun} {where}", "quiero {the} {noun} {where}"]
  ordinal: ["{the} {nth} {noun} desde la {from}", "{the} {nth} {noun} empezando por la {from}"]
  size: ["{the} {noun} más grande", "{the} {noun} más {small}"]
  relation: ["{the} {noun} al lado {lof} {lnoun} {ladj}", "{the} {noun} cerca {lof} {lnoun} {ladj}"]
  negation: ["{the} {noun} que no es {other}", "{the} {noun} que no sea {other}", "{the} {noun}, pero no {the} {other}"]
  correction: "no, {the} {adj}"
  words:
    where: {left: [a la izquierda, de la izquierda], right: [a la derecha, de la derecha],
            top: [del fondo, de atrás], bottom: [de delante, más cerca de mí]}
    from: {left: izquierda, right: derecha}
    nth: {m: [primer, segundo, tercer, cuarto, quinto], f: [primera, segunda, tercera, cuarta, quinta]}
    small: {m: pequeño, f: pequeña}
    of: {m: del, f: de la}
fr:
  attributes: ["{the} {noun} {adj}", "tu peux m'apporter {the} {noun} {adj} s'il te plaît", "je voudrais {the} {noun} {adj}",
               "{noun} {adj}"]
  category: ["{the} {noun}", "{the} {noun} s'il vous plaît", "donne-moi {the} {noun}"]
  location: ["{the} {noun} {where}", "je veux {the} {noun} {where}"]
  ordinal: ["{art} {nth} {bare} en partant de la {from}", "{art} {nth} {bare} à partir de la {from}"]
  size: ["{big} {bare}", "{small} {bare}"]
  relation: ["{the} {noun} à côté {lof} {lnoun} {ladj}", "{the} {noun} près {lof} {lnoun} {ladj}"]
  negation: ["{the} {noun} qui n'est pas {other}", "{the} {noun} pas {other}", "{the} {noun}, mais pas {art} {other}"]
  correction: "non, {the} {adj}"
  words:
    where: {left: [à gauche, sur la gauche], right: [à droite, sur la droite],
            top: [du fond, au fond], bottom: [devant, le plus près de moi]}
    from: {left: gauche, right: droite}
    nth: {m: [premier, deuxième, troisième, quatrième, cinquième], f: [première, deuxième, troisième, quatrième, cinquième]}
    big: {m: le plus grand, f: la plus grande}
    small: {m: le plus petit, f: la plus petite}
    of: {m: du, f: de la, elided: "de l'"}

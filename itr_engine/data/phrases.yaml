# What the engine itself says or fills into prompts, per locale (a flow's own prompts live
# in the flow). `question` is the noun of the {asked} placeholder: [singular, plural].
# `ask` is the {question} placeholder of an attribute question (a flow's prompt for it,
# or the whole prompt when a best state's flow gives none for that attribute); `other`
# is used for an attribute not listed, with its name for {attribute}.
# `clutter_levels`: Table 6's words for levels 1-5, as the workload sentences say them
# (`workload_first` begins the first prompt of a flow with `announce: workload`;
# `workload_now` answers "how hard is it?"; `workload_one` when one candidate is left).
en:
  question: [question, questions]
  help: "You can answer: {known}."
  help_describe: "Or describe it in one go, as you would to a person: \"the red mug on the left\", \"the second plate from the left\"."
  help_commands: "At any question: repeat, back, start over, quit, how hard is it?"
  clutter_levels: [not cluttered, moderately cluttered, very cluttered, "very, very cluttered", extremely cluttered]
  workload_first: "The table is {clutter}; most things here take about {n} {questions}."
  workload_now: "{count} things could still be it; among them it is {clutter}, and most take about {n} more {questions}."
  workload_one: "Only one thing is left: no more questions, just tell me whether it is the one."
  not_known: "I know no '{word}' here; I see {kinds}."
  # the same at a question about an attribute other than the kind of thing: its values here
  not_known_values:
    color: "I know no '{word}' here; the colours I see are {values}."
    material: "I know no '{word}' here; the things I see are made of {values}."
    size: "I know no '{word}' here; the sizes I see are {values}."
    other: "I know no '{word}' here; the {attribute} values I see are {values}."
  no_objects: I see no objects here, so there is nothing to find.
  nothing_back: "There is nothing to go back to: this is the first question."
  flow_changed: The dialogue has changed since we last spoke, so I start again.
  # "the second one" with no side said, at a question of its own: how it was counted
  counted_from_left: "Counting from the left: number {n}."
  counted_last: "Counting from the left: the last one."
  # a description whose side no object it names is on: said, then where the nearest is
  not_there: "There is no {what} {where}; {the_what} is at {position}."
  not_there_many: "There is no {what} {where}."
  ask:
    category: What kind of thing is it?
    shape: What shape is it?
    color: What colour is it?
    size: How big is it?
    material: What is it made of?
    pattern: What pattern does it have?
    other: "What {attribute} is it?"
fr:
  question: [question, questions]
  help: "Vous pouvez répondre : {known}."
  help_describe: "Ou le décrire d'un coup, comme à une personne : « la tasse rouge à gauche »."
  help_commands: "À chaque question : répète, retour, recommencer, quitter, c'est difficile ?"
  clutter_levels: [peu encombrée, moyennement encombrée, très encombrée, "très, très encombrée", extrêmement encombrée]
  workload_first: "La table est {clutter} ; la plupart des objets ici demandent environ {n} {questions}."
  workload_now: "{count} objets sont encore possibles, sur une table {clutter} ; la plupart demandent encore environ {n} {questions}."
  workload_one: "Il ne reste qu'un objet : plus de questions, dites-moi seulement si c'est le bon."
  not_known: "Je ne connais pas de « {word} » ici ; je vois des {kinds}."
  not_known_values:
    color: "Je ne connais pas de « {word} » ici ; les couleurs que je vois : {values}."
    material: "Je ne connais pas de « {word} » ici ; ce que je vois est en {values}."
    size: "Je ne connais pas de « {word} » ici ; les tailles que je vois : {values}."
    other: "Je ne connais pas de « {word} » ici ; les valeurs de « {attribute} » que je vois : {values}."
  no_objects: "Je ne vois aucun objet ici : il n'y a rien à trouver."
  nothing_back: "Il n'y a rien avant : c'est la première question, on ne peut pas revenir en arrière."
  flow_changed: "Le dialogue a changé depuis notre dernier échange : je recommence."
  counted_from_left: "En comptant depuis la gauche : le numéro {n}."
  counted_last: "En comptant depuis la gauche : la dernière place."
  not_there:
    m: "Il n'y a pas de {what} {where} ; {the_what} est {position}."
    elided: "Il n'y a pas d'{what} {where} ; {the_what} est {position}."
  not_there_many:
    m: "Il n'y a pas de {what} {where}."
    elided: "Il n'y a pas d'{what} {where}."
  ask:  # a question about candidates that are all feminine: its "f" ("De quelle couleur est-elle ?")
    category: "Qu'est-ce que c'est ?"
    shape: {m: "De quelle forme est-il ?", f: "De quelle forme est-elle ?"}
    color: {m: "De quelle couleur est-il ?", f: "De quelle couleur est-elle ?"}
    size: {m: "Quelle taille fait-il ?", f: "Quelle taille fait-elle ?"}
    material: {m: "En quoi est-il fait ?", f: "En quoi est-elle faite ?"}
    pattern: {m: "Quel motif a-t-il ?", f: "Quel motif a-t-elle ?"}
    other: "Quel est son attribut « {attribute} » ?"
es:
  question: [pregunta, preguntas]
  help: "Puede responder: {known}."
  help_describe: "O describirlo de una vez, como a una persona: «la taza roja a la izquierda»."
  help_commands: "En cualquier pregunta: repite, atrás, empezar de nuevo, salir, ¿es difícil?"
  clutter_levels: [poco desordenada, moderadamente desordenada, muy desordenada, "muy, muy desordenada", extremadamente desordenada]
  workload_first: "La mesa está {clutter}; la mayoría de las cosas aquí llevan unas {n} {questions}."
  workload_now: "Aún pueden ser {count} cosas, en una mesa {clutter}; la mayoría llevan unas {n} {questions} más."
  workload_one: "Solo queda una cosa: no hay más preguntas, dígame solo si es esa."
  not_known: "No conozco ningún «{word}» aquí; veo {kinds}."
  not_known_values:
    color: "No conozco ningún «{word}» aquí; los colores que veo son {values}."
    material: "No conozco ningún «{word}» aquí; lo que veo es de {values}."
    size: "No conozco ningún «{word}» aquí; los tamaños que veo son {values}."
    other: "No conozco ningún «{word}» aquí; los valores de «{attribute}» que veo son {values}."
  no_objects: "No veo ningún objeto aquí: no hay nada que buscar."
  nothing_back: "No hay nada a lo que volver: esta es la primera pregunta."
  flow_changed: "El diálogo ha cambiado desde la última vez, así que empiezo de nuevo."
  counted_from_left: "Contando desde la izquierda: el número {n}."
  counted_last: "Contando desde la izquierda: el último puesto."
  not_there:
    m: "No hay ningún {what} {where}; {the_what} está {position}."
    f: "No hay ninguna {what} {where}; {the_what} está {position}."
  not_there_many:
    m: "No hay ningún {what} {where}."
    f: "No hay ninguna {what} {where}."
  ask:
    category: "¿Qué es?"
    shape: "¿De qué forma es?"
    color: "¿De qué color es?"
    size: "¿De qué tamaño es?"
    material: "¿De qué material es?"
    pattern: "¿Qué dibujo tiene?"
    other: "¿Cuál es su {attribute}?"

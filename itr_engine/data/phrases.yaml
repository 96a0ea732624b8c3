# What the engine itself says or fills into prompts, per locale (a flow's own prompts live
# in the flow). `question` is the noun of the {asked} placeholder: [singular, plural].
# `ask` is the {question} placeholder of an attribute question (a flow's prompt for it,
# or the whole prompt when a best state's flow gives none for that attribute); `other`
# is used for an attribute not listed, with its name for {attribute}.
en:
  question: [question, questions]
  help: "You can answer: {known}."
  help_describe: "Or describe it in one go, as you would to a person: \"the red mug on the left\", \"the second plate from the left\"."
  help_commands: "At any question: repeat, back, start over, quit."
  not_known: "I know no '{word}' here; I see {kinds}."
  no_objects: I see no objects here, so there is nothing to find.
  flow_changed: The dialogue has changed since we last spoke, so I start again.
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
  help_commands: "À chaque question : répète, retour, recommencer, quitter."
  not_known: "Je ne connais pas de « {word} » ici ; je vois des {kinds}."
  no_objects: "Je ne vois aucun objet ici : il n'y a rien à trouver."
  flow_changed: "Le dialogue a changé depuis notre dernier échange : je recommence."
  ask:
    category: "Qu'est-ce que c'est ?"
    shape: "De quelle forme est-il ?"
    color: "De quelle couleur est-il ?"
    size: "Quelle taille fait-il ?"
    material: "En quoi est-il fait ?"
    pattern: "Quel motif a-t-il ?"
    other: "Quel est son attribut « {attribute} » ?"
es:
  question: [pregunta, preguntas]
  help: "Puede responder: {known}."
  help_describe: "O describirlo de una vez, como a una persona: «la taza roja a la izquierda»."
  help_commands: "En cualquier pregunta: repite, atrás, empezar de nuevo, salir."
  not_known: "No conozco ningún «{word}» aquí; veo {kinds}."
  no_objects: "No veo ningún objeto aquí: no hay nada que buscar."
  flow_changed: "El diálogo ha cambiado desde la última vez, así que empiezo de nuevo."
  ask:
    category: "¿Qué es?"
    shape: "¿De qué forma es?"
    color: "¿De qué color es?"
    size: "¿De qué tamaño es?"
    material: "¿De qué material es?"
    pattern: "¿Qué dibujo tiene?"
    other: "¿Cuál es su {attribute}?"

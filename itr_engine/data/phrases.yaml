# What the engine itself says or fills into prompts, per locale (a flow's own prompts live
# in the flow). `question` is the noun of the {asked} placeholder: [singular, plural].
en:
  question: [question, questions]
  no_objects: I see no objects here, so there is nothing to find.
fr:
  question: [question, questions]
  no_objects: "Je ne vois aucun objet ici : il n'y a rien à trouver."
es:
  question: [pregunta, preguntas]
  no_objects: "No veo ningún objeto aquí: no hay nada que buscar."

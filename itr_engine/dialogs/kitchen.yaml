# A kitchen, IVR style: "what kind of thing?" first (a detector knows categories), then
# "what colour?" among those, then whatever tells the rest apart best (what it is made
# of, or a cut through them: "Is it one of the 2 on the left?"), a numbered choice when
# few are left, and "is this it?". An answer that matches nothing is asked another way; a
# "no" at "is this it?" looks again without the objects rejected.
# The vocabulary says which words mean the same thing *here*: in this kitchen a cup is a
# mug, a tumbler a glass, a skillet a pan.
flow: kitchen
version: 1
description: Kitchen objects by category, then colour, then what tells them apart; a numbered choice when few are left.
locale: en
max_questions: 20
on_flow_change: restart
policy: information_gain
descriptions: true   # "the red square on the left" answers several questions at once
start: what

vocabulary:
  category:
    mug: [cup, cups, coffee cup, teacup]
    glass: [tumbler, tumblers, beaker]
    pan: [skillet, skillets, frying pan]
    utensil: [ladle, whisk, tongs]
    napkin: [tissue, cloth]

retries:
  max: 2
  nomatch:
    - en: "Sorry, I did not understand \"{heard}\". I can take: {known}."
      fr: "Pardon, je n'ai pas compris « {heard} ». Je peux prendre : {known}."
      es: "Perdón, no he entendido «{heard}». Puedo entender: {known}."
    - en: "Please say one of: {known}. {prompt}"
      fr: "Dites l'un de : {known}. {prompt}"
      es: "Diga uno de: {known}. {prompt}"
  noinput:
    - en: "I did not get an answer. {prompt}"
      fr: "Je n'ai pas eu de réponse. {prompt}"
      es: "No he recibido respuesta. {prompt}"
    - en: "Please type an answer ({known}). {prompt}"
      fr: "Tapez une réponse ({known}). {prompt}"
      es: "Escriba una respuesta ({known}). {prompt}"

exits:
  nomatch: not_understood
  quit: abandoned
  max_questions: not_found
  empty: no_objects

states:
  what:
    inquiry: attribute
    attribute: category
    prompt:
      en: "I see {inventory}. What kind of thing is it?"
      fr: "Je vois {inventory}. Qu'est-ce que c'est ?"
      es: "Veo {inventory}. ¿Qué es?"
    next:
      unique: confirm
      ambiguous: which_color
      none_found: not_here

  not_here:
    inquiry: say
    prompt:
      en: "I see no such thing here; let me ask another way."
      fr: "Je ne vois rien de tel ici ; je vais demander autrement."
      es: "No veo nada así aquí; preguntaré de otra forma."
    next: ask

  which_color:
    inquiry: attribute
    attribute: color
    prompt:
      en: "I see {candidates}. What colour is it?"
      fr: "Je vois {candidates}. De quelle couleur est-{it} ?"
      es: "Veo {candidates}. ¿De qué color es?"
    next:
      unique: confirm
      ambiguous: ask
      none_found: contradicted

  ask:
    inquiry: best
    choose_when: count <= 3
    prompts:
      attribute:
        en: "{count} could be it. {question}"
        fr: "{count} pourraient l'être. {question}"
        es: "Podría ser cualquiera de {count}. {question}"
      location:
        en: "Is it one of the {n} on the {side}?"
        fr: "Est-ce {one} {n} {where} ?"
        es: "¿Es {one} {n} {where}?"
    next:
      choose: pick
      unique: confirm
      ambiguous: ask
      none_found: contradicted

  contradicted:
    inquiry: say
    prompt:
      en: "That doesn't match anything I still have in mind, so let me ask another way."
      fr: "Cela ne correspond à rien de ce que j'ai encore en tête ; je vais demander autrement."
      es: "Eso no coincide con nada de lo que tengo en mente; se lo preguntaré de otra forma."
    next: ask

  pick:
    inquiry: choose
    prompt:
      en: "Which one is it? {options} (or none)"
      fr: "{which} est-ce ? {options} (ou {none})"
      es: "¿Cuál es? {options} (o {none})"
    next:
      chosen: confirm
      no: start_over

  confirm:
    inquiry: confirm
    prompt:
      en: "Is this it: {object}?"
      fr: "Est-ce {this} : {object} ?"
      es: "¿Es {this}: {object}?"
    next:
      yes: identified
      no: start_over

  start_over:
    inquiry: say
    reset: all
    prompt:
      en: "Sorry. Let me look again, leaving out what you said no to."
      fr: "Pardon. Je cherche à nouveau, sans ce que vous avez refusé."
      es: "Perdón. Vuelvo a buscar, sin lo que ha rechazado."
    next:
      - {when: "count == 0", goto: look_again}
      - {goto: ask}

  look_again:
    inquiry: say
    reset: everything
    prompt:
      en: "I have ruled out every object. One of my answers must have been wrong, so I start afresh."
      fr: "J'ai écarté tous les objets. Une réponse devait être fausse : je recommence de zéro."
      es: "He descartado todos los objetos. Alguna respuesta debió de ser errónea, así que empiezo de cero."
    next: ask

  identified:
    final: identified
    prompt:
      en: "Found it: {object}, after {asked}."
      fr: "Trouvé : {object}, en {asked}."
      es: "Encontrado: {object}, tras {asked}."

  not_found:
    final: not_identified
    prompt:
      en: I am unable to find it; it may be hidden.
      fr: Je n'arrive pas à le trouver ; il est peut-être caché.
      es: No consigo encontrarlo; puede que esté oculto.

  no_objects:
    final: not_identified
    prompt:
      en: I see no objects here, so there is nothing to find.
      fr: "Je ne vois aucun objet ici : il n'y a rien à trouver."
      es: "No veo ningún objeto aquí: no hay nada que buscar."

  not_understood:
    final: abandoned
    prompt:
      en: I could not understand the answers, so I stop here.
      fr: Je n'ai pas compris les réponses ; je m'arrête ici.
      es: No he entendido las respuestas, así que lo dejo aquí.

  abandoned:
    final: abandoned
    prompt:
      en: Stopped. Ask me again any time.
      fr: Arrêté. Redemandez-moi quand vous voulez.
      es: Detenido. Pregúnteme de nuevo cuando quiera.

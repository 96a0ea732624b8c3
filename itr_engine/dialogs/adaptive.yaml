# Fewer questions than the thesis (its Chapter 4 names the two faults this fixes):
#   - the information-gain policy picks each question, about any attribute the objects
#     carry (shape, colour; what kind of thing, material for a detector's objects) or a cut
#     through the candidates ("Is it one of the 3 on the left?"), for the most expected information,
#     and never asks a question whose every answer would leave the candidates as they are;
#   - when few candidates are left (choose_when), it offers them as a numbered choice;
#   - a wrong answer is recovered from: an answer that matches nothing is set aside and
#     asked another way; a "no" at "is this it?" (or "none" at the choice) starts the
#     inquiry again without the objects rejected so far; when every object has been
#     rejected, a "no" must have been a mistake, and it starts afresh.
flow: adaptive
version: 1
description: The information-gain policy, a numbered choice when few are left, recovery from wrong answers.
locale: en           # prompts in en, fr and es; answers understood in each (data/locales/)
max_questions: 20
on_flow_change: restart
policy: information_gain
descriptions: true   # "the red square on the left" answers several questions at once
start: ask

retries:
  max: 2
  nomatch:
    - en: "Sorry, I did not understand \"{heard}\". I know: {known}."
      fr: "Pardon, je n'ai pas compris « {heard} ». Je connais : {known}."
      es: "Perdón, no he entendido «{heard}». Conozco: {known}."
    - en: "Please answer with one of: {known}. {prompt}"
      fr: "Répondez par l'un de : {known}. {prompt}"
      es: "Responda con uno de: {known}. {prompt}"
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
  ask:
    inquiry: best
    choose_when: count <= 4
    prompts:
      shape:
        en: "{count} objects could be it. What shape is it?"
        fr: "{count} objets pourraient l'être. De quelle forme est-il ?"
        es: "Podría ser cualquiera de {count} objetos. ¿De qué forma es?"
      color:
        en: "{count} objects could be it. What colour is it?"
        fr: "{count} objets pourraient l'être. De quelle couleur est-il ?"
        es: "Podría ser cualquiera de {count} objetos. ¿De qué color es?"
      attribute:
        en: "{count} objects could be it. {question}"
        fr: "{count} objets pourraient l'être. {question}"
        es: "Podría ser cualquiera de {count} objetos. {question}"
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
      en: "That doesn't match any of the objects I still have in mind, so let me ask another way."
      fr: "Cela ne correspond à aucun des objets que j'ai encore en tête ; je vais demander autrement."
      es: "Eso no coincide con ninguno de los objetos que tengo en mente; se lo preguntaré de otra forma."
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

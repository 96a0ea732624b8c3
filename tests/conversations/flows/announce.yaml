# A flow that begins by saying how hard the task is (announce: workload), in three languages.
flow: announce
version: 1
description: Says how cluttered the table is and how many questions to expect, then asks.
locale: en
max_questions: 20
policy: information_gain
announce: workload
start: ask

retries:
  max: 2
  nomatch:
    - en: "Sorry, I did not understand. I know: {known}."
      fr: "Pardon, je n'ai pas compris. Je connais : {known}."
      es: "Perdón, no he entendido. Conozco: {known}."
  noinput:
    - en: "I did not get an answer. {prompt}"
      fr: "Je n'ai pas eu de réponse. {prompt}"
      es: "No he recibido respuesta. {prompt}"

exits:
  nomatch: abandoned
  quit: abandoned
  max_questions: not_found
  empty: abandoned

states:
  ask:
    inquiry: best
    prompts:
      attribute:
        en: "{count} objects could be it. {question}"
        fr: "{count} objets pourraient l'être. {question}"
        es: "Podría ser cualquiera de {count} objetos. {question}"
      location:
        en: "Is it one of the {n} on the {side}?"
        fr: "Est-ce l'un des {n} {where} ?"
        es: "¿Es uno de los {n} {where}?"
    next:
      choose: pick
      unique: confirm
      ambiguous: ask
      none_found: not_found

  pick:
    inquiry: choose
    prompt:
      en: "Which one is it? {options}"
      fr: "Lequel est-ce ? {options}"
      es: "¿Cuál es? {options}"
    next:
      chosen: confirm
      no: not_found

  confirm:
    inquiry: confirm
    prompt:
      en: "Is this it: {object}?"
      fr: "Est-ce celui-ci : {object} ?"
      es: "¿Es este: {object}?"
    next:
      yes: identified
      no: not_found

  identified:
    final: identified
    prompt:
      en: "Found it: {object}, after {asked}."
      fr: "Trouvé : {object}, après {asked}."
      es: "Encontrado: {object}, tras {asked}."
  not_found:
    final: not_identified
    prompt:
      en: "I could not find it."
      fr: "Je ne l'ai pas trouvé."
      es: "No lo he encontrado."
  abandoned:
    final: abandoned
    prompt:
      en: "Goodbye."
      fr: "Au revoir."
      es: "Adiós."

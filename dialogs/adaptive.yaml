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
locale: en
max_questions: 20
on_flow_change: restart
policy: information_gain
descriptions: true   # "the red square on the left" answers several questions at once
start: ask

retries:
  max: 2
  nomatch:
    - "Sorry, I did not understand \"{heard}\". I know: {known}."
    - "Please answer with one of: {known}. {prompt}"
  noinput:
    - "I did not get an answer. {prompt}"
    - "Please type an answer ({known}). {prompt}"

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
      shape: "{count} objects could be it. What shape is it?"
      color: "{count} objects could be it. What colour is it?"
      attribute: "{count} objects could be it. {question}"
      location: "Is it one of the {n} on the {side}?"
    next:
      choose: pick
      unique: confirm
      ambiguous: ask
      none_found: contradicted

  contradicted:
    inquiry: say
    prompt: "That fits none of the {count} objects I still have in mind, so let me ask another way."
    next: ask

  pick:
    inquiry: choose
    prompt: "Which one is it? {options} (or none)"
    next:
      chosen: confirm
      no: start_over

  confirm:
    inquiry: confirm
    prompt: "Is this it: {object}?"
    next:
      yes: identified
      no: start_over

  start_over:
    inquiry: say
    reset: all
    prompt: "Sorry. Let me look again, leaving out what you said no to."
    next:
      - {when: "count == 0", goto: look_again}
      - {goto: ask}

  look_again:
    inquiry: say
    reset: everything
    prompt: "I have ruled out every object. One of my answers must have been wrong, so I start afresh."
    next: ask

  identified:
    final: identified
    prompt: "Found it: {object}, after {asked}."

  not_found:
    final: not_identified
    prompt: I am unable to find it; it may be hidden.

  no_objects:
    final: not_identified
    prompt: I see no objects here, so there is nothing to find.

  not_understood:
    final: abandoned
    prompt: I could not understand the answers, so I stop here.

  abandoned:
    final: abandoned
    prompt: Stopped. Ask me again any time.

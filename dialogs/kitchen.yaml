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
    - "Sorry, I did not understand \"{heard}\". I can take: {known}."
    - "Please say one of: {known}. {prompt}"
  noinput:
    - "I did not get an answer. {prompt}"
    - "Please type an answer ({known}). {prompt}"

exits:
  nomatch: not_understood
  quit: abandoned
  max_questions: not_found
  empty: no_objects

states:
  what:
    inquiry: attribute
    attribute: category
    prompt: "I see {inventory}. What kind of thing is it?"
    next:
      unique: confirm
      ambiguous: which_color
      none_found: not_here

  not_here:
    inquiry: say
    prompt: "I see no such thing here; let me ask another way."
    next: ask

  which_color:
    inquiry: attribute
    attribute: color
    prompt: "I see {candidates}. What colour is it?"
    next:
      unique: confirm
      ambiguous: ask
      none_found: contradicted

  ask:
    inquiry: best
    choose_when: count <= 3
    prompts:
      attribute: "{count} could be it. {question}"
      location: "Is it one of the {n} on the {side}?"
    next:
      choose: pick
      unique: confirm
      ambiguous: ask
      none_found: contradicted

  contradicted:
    inquiry: say
    prompt: "That fits none of the {count} I still have in mind, so let me ask another way."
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

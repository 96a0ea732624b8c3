# The dialogue of the thesis (Chapter 2.1, Figures 6-8), exactly:
#   ask shape; if it matches, highlight those objects; if more than one, ask colour
#   among them; if the shape matched nothing, ask colour over the whole scene; if
#   still more than one, halve the current region, left/right first, then
#   top/bottom, alternating, each a yes/no question; when one is left, "is this it?";
#   "no" there means the object may be occluded (NOQ = max_questions = 50).
# Its weaknesses are kept on purpose (thesis Chapter 4): it asks about halves even
# when every candidate is on one side, and always in this order.
flow: thesis
version: 1
description: The 2010 thesis method, shape then colour then location halving.
locale: en
max_questions: 50
policy: fixed
start: ask_shape

retries:
  max: 2
  nomatch:
    - "Sorry, I did not understand \"{heard}\". I know: {known}."
    - "Please answer with one word, one of: {known}. {prompt}"
  noinput:
    - "I did not get an answer. {prompt}"
    - "Please type an answer ({known}). {prompt}"

exits:
  nomatch: not_understood
  quit: abandoned
  max_questions: occluded
  empty: no_objects

states:
  ask_shape:
    inquiry: shape
    prompt: What shape is the object?
    next:
      none_found: ask_color_everywhere
      unique: confirm
      ambiguous: ask_color

  ask_color:
    inquiry: color
    scope: candidates
    prompt: "I see {count} {shape}s. What colour is it?"
    next:
      unique: confirm
      ambiguous: locate
      none_found: locate

  ask_color_everywhere:
    inquiry: color
    scope: scene
    prompt: "I see no {shape}. What colour is it?"
    next:
      unique: confirm
      ambiguous: locate
      none_found: occluded

  locate:
    inquiry: location
    split: [x, y]
    prompt: "{count} objects are highlighted. Is it on the {side}?"
    next:
      unique: confirm
      ambiguous: locate
      none_found: occluded

  confirm:
    inquiry: confirm
    prompt: "Is this it: {object}?"
    next:
      yes: identified
      no: occluded

  identified:
    final: identified
    prompt: "Found it: {object}, after {asked}."

  occluded:
    final: not_identified
    prompt: The object may be occluded; I am unable to recognize it.

  no_objects:
    final: not_identified
    prompt: I see no objects here, so there is nothing to find.

  not_understood:
    final: abandoned
    prompt: I could not understand the answers, so I stop here.

  abandoned:
    final: abandoned
    prompt: Stopped. Ask me again any time.

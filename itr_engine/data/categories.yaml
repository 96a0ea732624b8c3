# The clutter categories, as the thesis made them: the default categories file.
# `itr calibrate` writes a file of this format from a user's own survey; `--categories FILE`
# (itr clutter, itr workload, itr tui) and `Engine(..., categories=...)` take it instead of
# this one. A file may leave out any section but `format`: what it leaves out is taken from
# here. docs/calibration.md describes every key and how `itr calibrate` finds the numbers.
format: itr-categories 1
about: "the thesis: Table 6 (words), Table 8 (Feature Congestion), Tables 10-11 (workload, questions), Table 13"

# What each level means to a person: Table 6's words, a colour from green to red for the TUI
# and drawings (each stays its own in 256 and 16 colours: tests/tui/test_layout.py), and a short
# word for the badge.
levels:
  1: {words: Not Cluttered, short: easy, color: "#2e9e44"}
  2: {words: Moderately Cluttered, short: moderate, color: "#9ccc3c"}
  3: {words: Very Cluttered, short: harder, color: "#f2c12e"}
  4: {words: "Very, Very Cluttered", short: hard, color: "#f07f22"}
  5: {words: Extremely Cluttered, short: "very hard (it may not be found)", color: "#c62828"}

# Table 8: the Feature Congestion values of the images people agreed on most, per level. The
# ranges overlap; a value's level is the mean of the levels whose range holds it, rounded half
# up (how the thesis went from Table 8 to Table 9), and the nearest range's level when none does.
feature_congestion:
  1: [1.565, 1.5993]
  2: [1.5968, 1.7764]
  3: [1.6288, 1.8403]
  4: [1.7099, 1.7337]
  5: [1.684, 2.6626]

# Table 10: workload W of an object -> level. The printed ranges leave gaps (1.6239..1.8221
# etc.); a value belongs to the lowest level whose upper bound it does not exceed.
workload:
  1: [0.0, 1.6239]
  2: [1.8221, 2.8292]
  3: [3.5966, 5.8124]
  4: [6.821, 17.8143]
  5: [24.5325, .inf]

# Table 11: number of feedback questions (NOQ) -> level; 50 means "not identifiable".
# Table 12 pairs workload level k with NOQ level k.
questions:
  1: [1, 2]
  2: [3, 4]
  3: [5, 6]
  4: [7, 8]
  5: [9, 50]
# what the questions are: the thesis' own method (Table 11); a flow of ours may need fewer
questions_by: "the thesis' method"

# Table 13: averaged object clutter and scene clutter (Eq. 3) -> level (upper bounds).
averaged_object_clutter_upper: [0.6134, 1.2269, 1.8403, 2.4538, 3.0672]
scene_clutter_upper: [0.0128, 0.0256, 0.0384, 0.0512, 0.064]

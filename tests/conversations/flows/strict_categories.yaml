# A categories file as itr calibrate writes one, with lower workload levels than Table 10 (a
# home whose people found things harder): the announcement says so.
format: itr-categories 1
about: a test file, stricter than the thesis' Table 10
workload:
  1: [0.0, 1.0]
  2: [1.0, 1.2]
  3: [1.2, 2.0]
  4: [2.0, 3.0]
  5: [3.0, .inf]
questions_by: "a survey's dialogues"

# What each clutter category means to a person: Table 6's words, a colour from green
# to red for the TUI and drawings, and the questions to expect (Table 11's NOQ ranges;
# Table 12 pairs workload category k with NOQ category k).
categories:
  1: {words: Not Cluttered, short: easy, color: "#2e9e44", questions: "1-2"}
  2: {words: Moderately Cluttered, short: moderate, color: "#9ccc3c", questions: "3-4"}
  3: {words: Very Cluttered, short: harder, color: "#f2c12e", questions: "5-6"}
  4: {words: "Very, Very Cluttered", short: hard, color: "#f07f22", questions: "7-8"}
  5: {words: Extremely Cluttered, short: "very hard (it may not be found)", color: "#d7301f", questions: "9 or more"}
# the questions are what the thesis' own method needed (Table 11); a flow of ours may need fewer
sentence: "{short}: {questions} questions with the thesis' method"

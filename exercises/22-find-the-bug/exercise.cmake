set(EXERCISE_KIND bug)
set(EXERCISE_LIBS rl::tabular)
set(EXERCISE_LESSON lesson_control)

set(EXERCISE_LIBS rl::tabular)
set(EXERCISE_LESSON lesson_dp)

set(EXERCISE_LIBS rl::bandits)
set(EXERCISE_LESSON lesson_bandits)

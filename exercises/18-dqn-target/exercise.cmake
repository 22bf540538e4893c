set(EXERCISE_LIBS rl::deep)
set(EXERCISE_LESSON lesson_dqn)

set(EXERCISE_LIBS rl::deep)

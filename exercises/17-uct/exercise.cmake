set(EXERCISE_LIBS rl::planning)
set(EXERCISE_LESSON lesson_mcts)

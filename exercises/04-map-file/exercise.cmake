set(EXERCISE_LIBS rl::mdp rl::tabular)
set(EXERCISE_LESSON lesson_mdp)

# rl::pomdp: partially observable MDPs, beliefs and their solvers. The POMDP's underlying MDP is a
# FiniteMdp (QMDP, most-likely-state), and planning in belief space uses the Environment MCTS.
rl_add_module_from_folder(pomdp DEPS rl::mdp rl::tabular rl::planning)

rl_add_module_from_folder(tabular REGISTERS DEPS rl::mdp)

rl_add_module_from_folder(deep REGISTERS DEPS rl::mdp)

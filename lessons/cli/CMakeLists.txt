rl_add_module_from_folder(cli FOLDER lessons/cli DEPS rl::text rl::mdp rl::deep CLI11::CLI11 fmt::fmt)

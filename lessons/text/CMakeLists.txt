rl_add_module_from_folder(text FOLDER lessons/text DEPS rl::core fmt::fmt)

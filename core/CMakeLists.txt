# rl::core: what every module shares and links explicitly: the exceptions (errors.hpp), the
# vocabulary and the random number generator (types.hpp, rng.hpp), the self-registering
# registries (registry.hpp). Header-only.
rl_add_module_from_folder(core)

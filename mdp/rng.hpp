// Moved to core/rng.hpp, the base every module links (rl::core).
#pragma once
#include "core/rng.hpp"

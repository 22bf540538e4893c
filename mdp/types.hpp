// Moved to core/types.hpp, the base every module links (rl::core).
#pragma once
#include "core/types.hpp"

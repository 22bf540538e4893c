// Moved to core/registry.hpp, the base every module links (rl::core).
#pragma once
#include "core/registry.hpp"

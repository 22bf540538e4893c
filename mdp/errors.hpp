// Moved to core/errors.hpp, the base every module links (rl::core).
#pragma once
#include "core/errors.hpp"

// Intentionally small: the shared helpers are header-only (common.hpp).
#include "motionlab/common.hpp"

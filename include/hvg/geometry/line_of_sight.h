// Deprecated include path: line of sight on a grid lives in hvg/domain/line_of_sight.h.
#pragma once

#include "hvg/domain/line_of_sight.h"  // IWYU pragma: export

// Deprecated include path: the path validator lives in hvg/domain/path_validator.h.
#pragma once

#include "hvg/domain/path_validator.h"  // IWYU pragma: export

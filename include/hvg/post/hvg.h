// Deprecated include path: the HVG engine lives in hvg/engine/hvg.h.
#pragma once

#include "hvg/engine/hvg.h"  // IWYU pragma: export

// libFuzzer target fuzz_movingai_map: the property is checkMovingAiMap in fuzz_properties.h.
#include <cstddef>
#include <cstdint>

#include "fuzz_properties.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return hvg::fuzz::runTarget(hvg::fuzz::checkMovingAiMap, "fuzz_movingai_map", data, size);
}

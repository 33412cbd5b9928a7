// libFuzzer target fuzz_movingai_scen: the property is checkMovingAiScen in fuzz_properties.h.
#include <cstddef>
#include <cstdint>

#include "fuzz_properties.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return hvg::fuzz::runTarget(hvg::fuzz::checkMovingAiScen, "fuzz_movingai_scen", data, size);
}

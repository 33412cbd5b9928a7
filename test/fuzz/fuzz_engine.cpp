// libFuzzer target fuzz_engine: the property is checkEngine in fuzz_properties.h.
#include <cstddef>
#include <cstdint>

#include "fuzz_properties.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return hvg::fuzz::runTarget(hvg::fuzz::checkEngine, "fuzz_engine", data, size);
}

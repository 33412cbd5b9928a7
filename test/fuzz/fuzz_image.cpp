// libFuzzer target fuzz_image: the property is checkImage in fuzz_properties.h.
#include <cstddef>
#include <cstdint>

#include "fuzz_properties.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return hvg::fuzz::runTarget(hvg::fuzz::checkImage, "fuzz_image", data, size);
}

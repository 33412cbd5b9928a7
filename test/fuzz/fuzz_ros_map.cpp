// libFuzzer target fuzz_ros_map: the property is checkRosMap in fuzz_properties.h.
#include <cstddef>
#include <cstdint>

#include "fuzz_properties.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return hvg::fuzz::runTarget(hvg::fuzz::checkRosMap, "fuzz_ros_map", data, size);
}

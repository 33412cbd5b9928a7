// libFuzzer target fuzz_movingai_scen: the property is checkMovingAiScen in fuzz_properties.h.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_properties.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string failure = hvg::fuzz::checkMovingAiScen(data, size);
  if (!failure.empty()) {
    std::fprintf(stderr, "fuzz_movingai_scen: %s\n", failure.c_str());
    std::abort();
  }
  return 0;
}

# Sanitizer and fuzzing builds (docs/testing.md). Each is meant for its own build folder.
#   HVG_SANITIZE  AddressSanitizer + UndefinedBehaviorSanitizer on everything (the CI's second suite)
#   HVG_TSAN      ThreadSanitizer on everything (scripts/tsan.sh)
#   HVG_FUZZ      libFuzzer targets test/fuzz/fuzz_*.cpp, with ASan + UBSan (clang only)
option(HVG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HVG_TSAN "Build with ThreadSanitizer" OFF)
option(HVG_FUZZ "Build the libFuzzer targets in test/fuzz (clang only)" OFF)

if(HVG_TSAN AND (HVG_SANITIZE OR HVG_FUZZ))
  message(FATAL_ERROR "HVG_TSAN cannot be combined with HVG_SANITIZE or HVG_FUZZ: "
                      "ThreadSanitizer and AddressSanitizer exclude each other; use two build folders")
endif()

if(HVG_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HVG_FUZZ needs clang (libFuzzer), but the C++ compiler is "
                      "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}. Configure a fresh "
                      "folder with -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 "
                      "(scripts/fuzz.sh does)")
endif()

# UBSan findings abort (-fno-sanitize-recover) so that a test or a fuzzer cannot pass over one.
set(_hvg_asan_ubsan -fsanitize=address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
if(HVG_SANITIZE OR HVG_FUZZ)
  add_compile_options(${_hvg_asan_ubsan})
  add_link_options(-fsanitize=address,undefined)
endif()
if(HVG_FUZZ)
  # The library is instrumented for coverage; only the fuzz_* executables link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(HVG_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# libFuzzer targets (HVG_FUZZ=ON, clang only; scripts/fuzz.sh). Every fuzz_<name>.cpp here becomes
# the executable fuzz_<name>; its seed corpus is corpus/fuzz_<name>/. Adding a target is adding
# the .cpp file and the corpus folder: nothing to list here.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hvg::hvg)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  hvg_warnings(${name})
endforeach()

# cmake -DTEST_DIR=<test/> -DLIST=<file> -P check_test_sources.cmake: fails naming every
# *_test.cpp under TEST_DIR that is not in LIST (one absolute path a line: the sources the
# configured targets build, and those this configuration leaves out on purpose).
file(GLOB_RECURSE found RELATIVE ${TEST_DIR} ${TEST_DIR}/*_test.cpp)
file(STRINGS ${LIST} listed)
set(missing "")
foreach(source ${found})
  list(FIND listed "${TEST_DIR}/${source}" at)
  if(at EQUAL -1)
    list(APPEND missing "test/${source}")
  endif()
endforeach()
list(LENGTH found count)
if(missing)
  string(REPLACE ";" "\n  " shown "${missing}")
  message(FATAL_ERROR "test sources built by no target (add them to hvg_add_test in a "
                      "CMakeLists.txt under test/, or hvg_test_not_built where a configuration "
                      "leaves them out):\n  ${shown}")
endif()
message(STATUS "all ${count} *_test.cpp under test/ are built")

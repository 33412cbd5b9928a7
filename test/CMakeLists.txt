# The GoogleTest suite: one executable a *_test.cpp, ctest label = its folder (ctest -L geometry).

# hvg_add_test(<name> LABEL <labels> SOURCES <files> [LIBS <targets>] [DEPENDS <targets>]
#              [DEFINITIONS <defs>]): a test program linked with GoogleTest and hvg_test_support,
# its cases discovered by ctest. Used by test/exact and test/property too. The first label is
# the folder; "resource" marks tests that set resource limits in a child process (thread
# creation, address space, peak memory): the sanitizer runs skip them (ctest -LE resource), as
# sanitizer runtimes reserve far more address space than the limits leave.
function(hvg_add_test name)
  cmake_parse_arguments(T "" "" "LABEL;SOURCES;LIBS;DEPENDS;DEFINITIONS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  hvg_record_test_sources(${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} hvg::hvg hvg_test_support GTest::gtest
                                        GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HVG_SHARED_MAPS_DIR="${HVG_SHARED_MAPS_DIR}"
                                             HVG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             HVG_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                             ${T_DEFINITIONS})
  target_include_directories(${name} PRIVATE ${HVG_TEST_DIR})
  if(T_DEPENDS)
    add_dependencies(${name} ${T_DEPENDS})
  endif()
  hvg_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_LIST ${name}_cases)
  # The labels are set after discovery (gtest_discover_tests' PROPERTIES cannot carry a list).
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_file}
       "if(${name}_cases)\n  set_tests_properties(\${${name}_cases} PROPERTIES LABELS \"${T_LABEL}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
endfunction()
set(HVG_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# Every *_test.cpp under test/ is built by a target, or named by hvg_test_not_built() where this
# configuration leaves it out; the ctest test_sources_built fails on one that is neither.
function(hvg_record_test_sources)
  foreach(source ${ARGN})
    get_filename_component(path ${source} ABSOLUTE)
    set_property(GLOBAL APPEND PROPERTY HVG_TEST_SOURCES ${path})
  endforeach()
endfunction()
function(hvg_test_not_built)
  hvg_record_test_sources(${ARGN})
endfunction()

add_subdirectory(support)

foreach(t grid_limits_test grid_test lattice_moves_test random_map_test)
  hvg_add_test(${t} LABEL domain SOURCES domain/${t}.cpp)
endforeach()
# The exact clearance check of the robot-map tests (test/support/clearance.h) needs CGAL.
hvg_add_test(inflate_test LABEL domain SOURCES domain/inflate_test.cpp LIBS CGAL::CGAL)
hvg_add_test(inflate_limits_test LABEL domain resource SOURCES domain/inflate_limits_test.cpp)
foreach(t length_test line_of_sight_brute_test line_of_sight_test path_validator_test)
  hvg_add_test(${t} LABEL geometry SOURCES geometry/${t}.cpp LIBS CGAL::CGAL)
endforeach()
foreach(t bundled_data_test image_test movingai_test reader_fuzz_test reader_limits_test
          ros_map_test scenario_scale_test shared_maps_test)
  hvg_add_test(${t} LABEL io SOURCES io/${t}.cpp)
endforeach()
foreach(t anya_test astar_test baselines_shared_maps_test jps_test lattice_test map_edit_test
          search_limits_test search_shared_maps_test theta_star_test)
  hvg_add_test(${t} LABEL search SOURCES search/${t}.cpp)
endforeach()
foreach(t greedy_test hvg_crossings_test hvg_test post_processor_test string_pull_test
          thread_pool_test)
  hvg_add_test(${t} LABEL post SOURCES post/${t}.cpp)
endforeach()
hvg_add_test(hvg_memory_test LABEL post resource SOURCES post/hvg_memory_test.cpp)
foreach(t options_test stop_search_test stop_test)
  hvg_add_test(${t} LABEL util SOURCES util/${t}.cpp)
endforeach()
hvg_add_test(thread_pool_limits_test LABEL util resource SOURCES util/thread_pool_limits_test.cpp)
hvg_add_test(plan_many_test LABEL batch SOURCES batch/plan_many_test.cpp)
foreach(t pool_lifetime_test shared_engine_test shared_grid_test shared_search_test)
  hvg_add_test(${t} LABEL concurrency SOURCES concurrency/${t}.cpp)
endforeach()
hvg_add_test(fuzzer_regressions_test LABEL fuzz SOURCES fuzz/fuzzer_regressions_test.cpp)

add_subdirectory(exact)
add_subdirectory(property)

if(HVG_BUILD_OMPL)
  foreach(t grid_hvg_planner_test grid_validity_test hvg_path_simplifier_test robot_frames_test
          time_limit_test)
    hvg_add_test(${t} LABEL plugins SOURCES plugins/${t}.cpp LIBS hvg::ompl)
  endforeach()
  hvg_add_test(robot_map_test LABEL plugins SOURCES plugins/robot_map_test.cpp
               LIBS hvg::ompl CGAL::CGAL)
else()
  hvg_test_not_built(plugins/grid_hvg_planner_test.cpp plugins/grid_validity_test.cpp
                     plugins/hvg_path_simplifier_test.cpp plugins/robot_map_test.cpp)
endif()

if(HVG_BUILD_DEMOS)
  # cli_test runs bin/hvg; render_test draws with hvg_render.
  hvg_add_test(cli_test LABEL demos SOURCES demos/cli_test.cpp LIBS hvg_render DEPENDS hvg_cli
               DEFINITIONS HVG_BIN_DIR="$<TARGET_FILE_DIR:hvg_cli>")
  hvg_add_test(cli_jobs_test LABEL demos SOURCES demos/cli_jobs_test.cpp DEPENDS hvg_cli
               DEFINITIONS HVG_BIN_DIR="$<TARGET_FILE_DIR:hvg_cli>")
  hvg_add_test(cli_robot_test LABEL demos SOURCES demos/cli_robot_test.cpp LIBS CGAL::CGAL
               DEPENDS hvg_cli DEFINITIONS HVG_BIN_DIR="$<TARGET_FILE_DIR:hvg_cli>")
  hvg_add_test(cli_limits_test LABEL demos resource SOURCES demos/cli_limits_test.cpp
               DEPENDS hvg_cli DEFINITIONS HVG_BIN_DIR="$<TARGET_FILE_DIR:hvg_cli>")
  hvg_add_test(cli_outputs_test LABEL demos SOURCES demos/cli_outputs_test.cpp DEPENDS hvg_cli
               DEFINITIONS HVG_BIN_DIR="$<TARGET_FILE_DIR:hvg_cli>")
  hvg_add_test(render_test LABEL demos SOURCES demos/render_test.cpp
               LIBS hvg_render PkgConfig::CAIRO)
else()
  hvg_test_not_built(demos/cli_test.cpp demos/cli_jobs_test.cpp demos/cli_robot_test.cpp
                     demos/cli_limits_test.cpp demos/cli_outputs_test.cpp demos/render_test.cpp)
endif()

add_subdirectory(install)

# scripts/plot_bench.py on a tiny committed CSV fixture (docs/benchmarks.md). It needs Debian's
# python3 with python3-matplotlib (scripts/install-deps.sh), not a pyenv or venv python.
find_program(HVG_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HVG_SYSTEM_PYTHON3)
  set(HVG_SYSTEM_PYTHON3 python3)
endif()
add_test(NAME plot_bench_test
         COMMAND ${HVG_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bench/plot_bench_test.py
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_bench_test)
set_tests_properties(plot_bench_test PROPERTIES LABELS bench)
add_test(NAME plot_batch_test
         COMMAND ${HVG_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bench/plot_batch_test.py
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_batch_test)
set_tests_properties(plot_batch_test PROPERTIES LABELS bench)
# The Python module's pytest suite (python/tests, docs/python.md) on the build tree's package.
# Under ASan the interpreter is not instrumented: the runtime (and libstdc++, whose __cxa_throw
# ASan intercepts) is preloaded, and the interpreter's own allocations kept until exit are
# suppressed. Not under TSan (it cannot be preloaded into an uninstrumented program).
if(TARGET hvg_python AND NOT HVG_TSAN)
  set(_hvg_python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
      "HVG_SHARED_MAPS_DIR=${HVG_SHARED_MAPS_DIR}" "HVG_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "HVG_BIN_DIR=${PROJECT_BINARY_DIR}/bin")
  if(HVG_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE _hvg_asan_lib OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                    OUTPUT_VARIABLE _hvg_stdcxx_lib OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND _hvg_python_env "LD_PRELOAD=${_hvg_asan_lib} ${_hvg_stdcxx_lib}"
         "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1"
         "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan-python.supp:print_suppressions=0")
  endif()
  add_test(NAME python_tests
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_tests PROPERTIES LABELS python TIMEOUT 600
                                               ENVIRONMENT "${_hvg_python_env}")
endif()
# docs/benchmarks.md's tables are those scripts/plot_bench.py computes from the run the page names.
add_test(NAME benchmarks_doc
         COMMAND ${HVG_SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/plot_bench.py
                 --check-doc ${PROJECT_SOURCE_DIR}/docs/benchmarks.md)
set_tests_properties(benchmarks_doc PROPERTIES LABELS "bench;docs")
if(TARGET hvg_bench_support)
  hvg_add_test(homology_test LABEL bench SOURCES bench/homology_test.cpp LIBS hvg_bench_support)
else()
  hvg_test_not_built(bench/homology_test.cpp)
endif()

# Fails listing any test/**/*_test.cpp that no target builds (globbed when the test runs, so a
# file added since the last configure counts too).
get_property(hvg_test_sources GLOBAL PROPERTY HVG_TEST_SOURCES)
list(REMOVE_DUPLICATES hvg_test_sources)
string(REPLACE ";" "\n" hvg_test_sources_text "${hvg_test_sources}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_sources_built.txt "${hvg_test_sources_text}\n")
add_test(NAME test_sources_built
         COMMAND ${CMAKE_COMMAND} -DTEST_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                 -DLIST=${CMAKE_CURRENT_BINARY_DIR}/test_sources_built.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_sources.cmake)
set_tests_properties(test_sources_built PROPERTIES LABELS build)

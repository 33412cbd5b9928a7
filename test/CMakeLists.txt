# The GoogleTest suite: one executable a *_test.cpp, ctest label = its folder (ctest -L geometry).

# hvg_add_test(<name> LABEL <label> SOURCES <files> [LIBS <targets>] [DEPENDS <targets>]
#              [DEFINITIONS <defs>]): a test program linked with GoogleTest and hvg_test_support,
# its cases discovered by ctest. Used by test/exact and test/property too.
function(hvg_add_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS;DEPENDS;DEFINITIONS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${T_LABEL})
endfunction()
set(HVG_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(support)

foreach(t grid_test lattice_moves_test random_map_test)
  hvg_add_test(${t} LABEL domain SOURCES domain/${t}.cpp)
endforeach()
# The exact clearance check of the robot-map tests (test/support/clearance.h) needs CGAL.
hvg_add_test(inflate_test LABEL domain SOURCES domain/inflate_test.cpp LIBS CGAL::CGAL)
foreach(t length_test line_of_sight_brute_test line_of_sight_test path_validator_test)
  hvg_add_test(${t} LABEL geometry SOURCES geometry/${t}.cpp LIBS CGAL::CGAL)
endforeach()
foreach(t bundled_data_test image_test movingai_test reader_fuzz_test ros_map_test
          shared_maps_test)
  hvg_add_test(${t} LABEL io SOURCES io/${t}.cpp)
endforeach()
foreach(t anya_test astar_test baselines_shared_maps_test jps_test lattice_test map_edit_test
          search_shared_maps_test theta_star_test)
  hvg_add_test(${t} LABEL search SOURCES search/${t}.cpp)
endforeach()
foreach(t greedy_test hvg_test string_pull_test thread_pool_test)
  hvg_add_test(${t} LABEL post SOURCES post/${t}.cpp)
endforeach()
foreach(t stop_search_test stop_test)
  hvg_add_test(${t} LABEL util SOURCES util/${t}.cpp)
endforeach()
foreach(t pool_lifetime_test shared_engine_test shared_grid_test)
  hvg_add_test(${t} LABEL concurrency SOURCES concurrency/${t}.cpp)
endforeach()
hvg_add_test(fuzzer_regressions_test LABEL fuzz SOURCES fuzz/fuzzer_regressions_test.cpp)

add_subdirectory(exact)
add_subdirectory(property)

if(HVG_BUILD_OMPL)
  foreach(t grid_hvg_planner_test grid_validity_test hvg_path_simplifier_test)
    hvg_add_test(${t} LABEL plugins SOURCES plugins/${t}.cpp LIBS hvg::ompl)
  endforeach()
  hvg_add_test(robot_map_test LABEL plugins SOURCES plugins/robot_map_test.cpp
               LIBS hvg::ompl CGAL::CGAL)
endif()

if(HVG_BUILD_DEMOS)
  # cli_test runs bin/hvg; render_test draws with hvg_render.
  hvg_add_test(cli_test LABEL demos SOURCES demos/cli_test.cpp LIBS hvg_render DEPENDS hvg_cli
               DEFINITIONS HVG_BIN_DIR="$<TARGET_FILE_DIR:hvg_cli>")
  hvg_add_test(cli_robot_test LABEL demos SOURCES demos/cli_robot_test.cpp LIBS CGAL::CGAL
               DEPENDS hvg_cli DEFINITIONS HVG_BIN_DIR="$<TARGET_FILE_DIR:hvg_cli>")
  hvg_add_test(render_test LABEL demos SOURCES demos/render_test.cpp
               LIBS hvg_render PkgConfig::CAIRO)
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
# docs/benchmarks.md's tables are those scripts/plot_bench.py computes from the run the page names.
add_test(NAME benchmarks_doc
         COMMAND ${HVG_SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/plot_bench.py
                 --check-doc ${PROJECT_SOURCE_DIR}/docs/benchmarks.md)
set_tests_properties(benchmarks_doc PROPERTIES LABELS "bench;docs")
if(TARGET hvg_bench_support)
  hvg_add_test(homology_test LABEL bench SOURCES bench/homology_test.cpp LIBS hvg_bench_support)
endif()

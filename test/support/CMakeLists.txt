# Helpers shared by tests: shared-maps location, random maps for property tests, child processes
# for resource tests.
add_library(hvg_test_support STATIC child_process.cpp test_support.cpp)
target_include_directories(hvg_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hvg_test_support PUBLIC hvg::hvg)
target_compile_definitions(hvg_test_support PRIVATE HVG_SHARED_MAPS_DIR="${HVG_SHARED_MAPS_DIR}"
                                                    HVG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hvg_warnings(hvg_test_support)

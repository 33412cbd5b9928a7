# ompl_benchmark: ompl::tools::Benchmark running GridHVG beside RRTConnect and RRT* on one map.
add_executable(ompl_benchmark ompl_benchmark.cpp)
target_link_libraries(ompl_benchmark PRIVATE hvg::hvg hvg::ompl)
target_compile_definitions(ompl_benchmark PRIVATE HVG_SHARED_MAPS_DIR="${HVG_SHARED_MAPS_DIR}")
hvg_warnings(ompl_benchmark)

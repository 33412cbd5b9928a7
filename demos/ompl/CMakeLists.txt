# ompl_benchmark: ompl::tools::Benchmark running GridHVG beside RRTConnect and RRT* on one map.
# Included from demos/CMakeLists.txt when the OMPL plugin is built.
if(TARGET ompl_benchmark OR NOT TARGET hvg::ompl)
  return()
endif()
add_executable(ompl_benchmark ${CMAKE_CURRENT_LIST_DIR}/ompl_benchmark.cpp)
target_link_libraries(ompl_benchmark PRIVATE hvg::hvg hvg::ompl)
target_compile_definitions(ompl_benchmark PRIVATE HVG_SHARED_MAPS_DIR="${HVG_SHARED_MAPS_DIR}")
hvg_warnings(ompl_benchmark)

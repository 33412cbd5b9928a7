# Benchmarks (docs/benchmarks.md). Every executable links hvg_bench_support: one timer, one query
# drawer, one CSV writer that names the machine.
add_library(hvg_bench_support STATIC support/bench_support.cpp)
target_include_directories(hvg_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvg_bench_support PUBLIC hvg::hvg)
target_compile_definitions(hvg_bench_support PRIVATE HVG_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                                                     HVG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hvg_warnings(hvg_bench_support)

# hvg_bench_add(<name> <source> [libraries...])
function(hvg_bench_add name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hvg_bench_support hvg::hvg ${ARGN})
  target_compile_definitions(${name} PRIVATE HVG_SHARED_MAPS_DIR="${HVG_SHARED_MAPS_DIR}")
  hvg_warnings(${name})
endfunction()

hvg_bench_add(hvg_bench hvg_bench.cpp)
hvg_bench_add(search_bench search_bench.cpp benchmark::benchmark)
hvg_bench_add(baselines_bench baselines_bench.cpp)
hvg_bench_add(thread_pool_bench thread_pool_bench.cpp benchmark::benchmark)
hvg_bench_add(paper_bench paper_bench.cpp)
# inflateGrid by map size and radius (docs/limits.md, "Inflation").
hvg_bench_add(inflate_bench inflate_bench.cpp)
# planMany with 1, 2, 4, ... workers on a whole scenario (docs/benchmarks.md, "Batches").
hvg_bench_add(batch_bench batch_bench.cpp)
# The engine's named steps (src/engine/hvg_internal.h), one Google Benchmark each.
hvg_bench_add(phase_bench phase_bench.cpp benchmark::benchmark)
target_include_directories(phase_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/engine)
# Where the graph phase's work goes per map (docs/algorithm.md, "Where the time goes").
hvg_bench_add(hvg_structure_bench hvg_structure_bench.cpp)
target_include_directories(hvg_structure_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/engine)
if(HVG_BUILD_OMPL)
  hvg_bench_add(simplify_bench ompl/simplify_bench.cpp hvg::ompl)
endif()

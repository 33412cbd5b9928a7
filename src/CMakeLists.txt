# The engine: hvg::hvg. Depends on CGAL (with GMP and MPFR), Boost's headers, libpng, yaml-cpp and
# threads; never on OMPL. One line a source: new files go in the list of their concern.
set(HVG_GEOMETRY_SOURCES
    geometry/length.cpp
    geometry/point.cpp)
set(HVG_DOMAIN_SOURCES
    domain/grid.cpp
    domain/inflate.cpp
    domain/join.cpp
    domain/lattice_moves.cpp
    domain/line_of_sight.cpp
    domain/path_validator.cpp
    domain/random_map.cpp)
set(HVG_IO_SOURCES
    io/image.cpp
    io/movingai.cpp
    io/read_file.cpp
    io/read_map.cpp
    io/ros_map.cpp)
set(HVG_SEARCH_SOURCES
    search/anya.cpp
    search/astar.cpp
    search/jps.cpp
    search/lattice.cpp
    search/planners.cpp
    search/theta_star.cpp)
set(HVG_ENGINE_SOURCES
    engine/hvg.cpp
    engine/hvg_blockers.cpp
    engine/hvg_candidates.cpp
    engine/hvg_graph.cpp
    engine/hvg_path.cpp
    engine/hvg_scan.cpp
    engine/hvg_shadow.cpp)
set(HVG_POST_SOURCES
    post/greedy.cpp
    post/hvg_plus.cpp
    post/post_processor.cpp
    post/string_pull.cpp)
set(HVG_BATCH_SOURCES
    batch/plan_many.cpp)
set(HVG_UTIL_SOURCES
    util/thread_pool.cpp)

add_library(hvg
            ${HVG_DOMAIN_SOURCES} ${HVG_GEOMETRY_SOURCES} ${HVG_IO_SOURCES} ${HVG_SEARCH_SOURCES}
            ${HVG_ENGINE_SOURCES} ${HVG_POST_SOURCES} ${HVG_BATCH_SOURCES} ${HVG_UTIL_SOURCES})
add_library(hvg::hvg ALIAS hvg)
set_target_properties(hvg PROPERTIES EXPORT_NAME hvg VERSION ${PROJECT_VERSION}
                                     SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_features(hvg PUBLIC cxx_std_17)
target_include_directories(hvg PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# CGAL::CGAL brings GMP and MPFR (exact length comparison, src/geometry/length.cpp, calls MPFR).
target_link_libraries(hvg PUBLIC Threads::Threads PRIVATE CGAL::CGAL Boost::boost PNG::PNG)
if(NOT MPFR_LIBRARIES OR NOT GMP_LIBRARIES)
  message(FATAL_ERROR "hvg needs GMP and MPFR (apt-get install libgmp-dev libmpfr-dev)")
endif()
target_include_directories(hvg SYSTEM PRIVATE ${MPFR_INCLUDE_DIR} ${GMP_INCLUDE_DIR})
# ROS map_server YAML files (src/io/ros_map.cpp).
target_link_libraries(hvg PRIVATE yaml-cpp)
hvg_warnings(hvg)

# The engine: hvg::hvg. Depends on CGAL, Boost and Eigen only, never on OMPL.
file(GLOB_RECURSE HVG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hvg ${HVG_SOURCES})
add_library(hvg::hvg ALIAS hvg)
target_include_directories(hvg PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(hvg PUBLIC Threads::Threads PRIVATE CGAL::CGAL Boost::boost Eigen3::Eigen)
# MPFR (exact length comparison, src/geometry/length.cpp) comes with CGAL's GMP support.
if(NOT MPFR_LIBRARIES OR NOT GMP_LIBRARIES)
  message(FATAL_ERROR "hvg needs GMP and MPFR (apt-get install libgmp-dev libmpfr-dev)")
endif()
target_include_directories(hvg SYSTEM PRIVATE ${MPFR_INCLUDE_DIR} ${GMP_INCLUDE_DIR})
target_link_libraries(hvg PRIVATE ${MPFR_LIBRARIES} ${GMP_LIBRARIES})
find_package(PNG REQUIRED)
target_link_libraries(hvg PRIVATE PNG::PNG)
# ROS map_server YAML files (src/io/ros_map.cpp).
find_package(yaml-cpp REQUIRED)
target_link_libraries(hvg PRIVATE yaml-cpp)
hvg_warnings(hvg)

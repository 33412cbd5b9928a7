# The engine: hvg::hvg. Depends on CGAL, Boost and Eigen only, never on OMPL.
file(GLOB_RECURSE HVG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hvg ${HVG_SOURCES})
add_library(hvg::hvg ALIAS hvg)
target_include_directories(hvg PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(hvg PUBLIC Threads::Threads PRIVATE CGAL::CGAL Boost::boost Eigen3::Eigen)
find_package(PNG REQUIRED)
target_link_libraries(hvg PRIVATE PNG::PNG)
hvg_warnings(hvg)

# The OMPL plugin: hvg::ompl. Grid-exact state and motion validity, the HVG path simplifier and
# the GridHVG planner for OMPL 1.5 (see docs/ompl.md).
file(GLOB HVG_OMPL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hvg_ompl ${HVG_OMPL_SOURCES})
add_library(hvg::ompl ALIAS hvg_ompl)
target_include_directories(hvg_ompl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hvg_ompl PUBLIC hvg::hvg ompl::ompl)
hvg_warnings(hvg_ompl)


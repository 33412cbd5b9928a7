# The OMPL plugin: hvg::ompl. Grid-exact state and motion validity, the HVG path simplifier and
# the GridHVG planner for OMPL 1.5 (see docs/ompl.md).
file(GLOB HVG_OMPL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hvg_ompl ${HVG_OMPL_SOURCES})
add_library(hvg::ompl ALIAS hvg_ompl)
target_include_directories(hvg_ompl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hvg_ompl PUBLIC hvg::hvg ompl::ompl)
hvg_warnings(hvg_ompl)

# The OMPL benchmark demo lives in demos/ompl; build it from here until demos/CMakeLists.txt adds it
# (demos/ompl/CMakeLists.txt ignores a second inclusion).
if(HVG_BUILD_DEMOS AND EXISTS ${PROJECT_SOURCE_DIR}/demos/ompl/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/demos/ompl ${CMAKE_CURRENT_BINARY_DIR}/demos-ompl)
endif()

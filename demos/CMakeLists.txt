# The drawing library hvg_render (used by bin/hvg too) and the demos.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)  # GLOBAL: test/demos draws too

# Pictures with cairo (PNG and SVG). Not part of the engine library.
add_library(hvg_render STATIC render/render.cpp)
add_library(hvg::render ALIAS hvg_render)
target_include_directories(hvg_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvg_render PUBLIC hvg::hvg PRIVATE PkgConfig::CAIRO)
hvg_warnings(hvg_render)

add_executable(floorplan_demo floorplan_demo.cpp)
target_link_libraries(floorplan_demo PRIVATE hvg::hvg hvg_render)
target_compile_definitions(floorplan_demo PRIVATE HVG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
hvg_warnings(floorplan_demo)

if(HVG_BUILD_OMPL)
  add_subdirectory(ompl)
endif()

# The hvg command line (bin/hvg), the drawing library hvg_render and the demos.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Pictures with cairo (PNG and SVG). Not part of the engine library.
add_library(hvg_render STATIC render/render.cpp)
add_library(hvg::render ALIAS hvg_render)
target_include_directories(hvg_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvg_render PUBLIC hvg::hvg PRIVATE PkgConfig::CAIRO)
hvg_warnings(hvg_render)

file(GLOB HVG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hvg/*.cpp)
add_executable(hvg_cli ${HVG_CLI_SOURCES})
set_target_properties(hvg_cli PROPERTIES OUTPUT_NAME hvg)
target_link_libraries(hvg_cli PRIVATE hvg::hvg hvg_render nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(hvg_cli PRIVATE HVG_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                           HVG_VERSION="${PROJECT_VERSION}")
hvg_warnings(hvg_cli)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/floorplan_demo.cpp)
  add_executable(floorplan_demo floorplan_demo.cpp)
  target_link_libraries(floorplan_demo PRIVATE hvg::hvg hvg_render)
  target_compile_definitions(floorplan_demo PRIVATE HVG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  hvg_warnings(floorplan_demo)
endif()

if(HVG_BUILD_OMPL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ompl/CMakeLists.txt)
  add_subdirectory(ompl)
endif()

# The tests of test/demos may draw (hvg_render); the end-to-end ones (cli*_test) run bin/hvg: build it
# first.
if(HVG_BUILD_TESTS)
  file(GLOB HVG_DEMO_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/demos/*_test.cpp)
  foreach(source ${HVG_DEMO_TESTS})
    get_filename_component(name ${source} NAME_WE)
    if(TARGET ${name})
      target_link_libraries(${name} PRIVATE hvg_render PkgConfig::CAIRO)
      if(name MATCHES "^cli")
        add_dependencies(${name} hvg_cli)
      endif()
    endif()
  endforeach()
endif()

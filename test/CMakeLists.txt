# One GoogleTest executable per *_test.cpp file, labelled by its folder (ctest -L geometry).
function(hvg_add_tests folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE HVG_SHARED_MAPS_DIR="${HVG_SHARED_MAPS_DIR}"
                                               HVG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               HVG_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                                               HVG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    hvg_warnings(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${folder})
  endforeach()
endfunction()

add_subdirectory(support)
hvg_add_tests(domain hvg::hvg hvg_test_support)
hvg_add_tests(geometry hvg::hvg hvg_test_support CGAL::CGAL)
hvg_add_tests(io hvg::hvg hvg_test_support)
hvg_add_tests(search hvg::hvg hvg_test_support)
hvg_add_tests(post hvg::hvg hvg_test_support)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/exact/CMakeLists.txt)
  add_subdirectory(exact)
endif()
if(HVG_BUILD_OMPL)
  hvg_add_tests(plugins hvg::hvg hvg::ompl hvg_test_support)
endif()
if(HVG_BUILD_DEMOS)
  hvg_add_tests(demos hvg::hvg hvg_test_support)
endif()

# Robot maps: the exact clearance check (test/support/clearance.h) needs CGAL.
foreach(name inflate_test robot_map_test cli_robot_test)
  if(TARGET ${name})
    target_link_libraries(${name} PRIVATE CGAL::CGAL)
  endif()
endforeach()

# hvg_exact: exact ground-truth oracles for tests and benchmarks (CGAL). Never part of hvg::hvg.
add_library(hvg_exact STATIC validity.cpp global_oracle.cpp homotopic_oracle.cpp homotopy_word.cpp)
target_include_directories(hvg_exact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvg_exact PUBLIC hvg::hvg PRIVATE CGAL::CGAL)
hvg_warnings(hvg_exact)

# One GoogleTest executable per test/exact/*_test.cpp, label "exact".
function(hvg_exact_tests folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*_test.cpp)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE HVG_SHARED_MAPS_DIR="${HVG_SHARED_MAPS_DIR}"
                                               HVG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    hvg_warnings(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${label})
  endforeach()
endfunction()

hvg_exact_tests(${CMAKE_CURRENT_SOURCE_DIR} exact hvg_exact hvg_property_support hvg_test_support)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../property/CMakeLists.txt)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../property ${CMAKE_CURRENT_BINARY_DIR}/../property)
endif()

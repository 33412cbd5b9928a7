# hvg_exact: exact ground-truth oracles for tests and benchmarks (CGAL). Never part of hvg::hvg.
add_library(hvg_exact STATIC validity.cpp global_oracle.cpp homotopic_oracle.cpp homotopy_word.cpp)
target_include_directories(hvg_exact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvg_exact PUBLIC hvg::hvg PRIVATE CGAL::CGAL)
hvg_warnings(hvg_exact)

hvg_add_test(exact_test LABEL exact SOURCES exact_test.cpp
             LIBS hvg_exact hvg_property_support)
hvg_add_test(hvg_plus_exact_test LABEL exact SOURCES hvg_plus_exact_test.cpp
             LIBS hvg_exact hvg_property_support)

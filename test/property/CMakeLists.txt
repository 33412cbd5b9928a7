# The property suite: random maps, random paths, oracle inequalities. Label "property";
# HVG_SOAK=N runs N instances instead of the default.
add_library(hvg_property_support STATIC path_gen.cpp property_check.cpp watchdog.cpp)
target_include_directories(hvg_property_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hvg_property_support PUBLIC hvg_exact hvg::hvg)
hvg_warnings(hvg_property_support)

foreach(t property_test regressions_test)
  hvg_add_test(${t} LABEL property SOURCES ${t}.cpp LIBS hvg_property_support hvg_exact)
endforeach()

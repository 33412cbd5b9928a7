# The OMPL plugin: hvg::ompl (exported as a component of the hvg package). Grid-exact state and
# motion validity, the HVG path simplifier and the GridHVG planner for OMPL 1.5 (docs/ompl.md).
# OMPL, Boost's libraries and Eigen are found by the top-level CMakeLists.txt (cmake/OmplTarget.cmake).
set(HVG_OMPL_SOURCES
    src/GridHVG.cpp
    src/GridMap.cpp
    src/GridMotionValidator.cpp
    src/GridSetup.cpp
    src/GridSupport.cpp
    src/GridSupport.h
    src/GridValidityChecker.cpp
    src/HVGPathSimplifier.cpp)
set(HVG_OMPL_HEADERS
    include/hvg_ompl/GridHVG.h
    include/hvg_ompl/GridMap.h
    include/hvg_ompl/GridMotionValidator.h
    include/hvg_ompl/GridSetup.h
    include/hvg_ompl/GridValidityChecker.h
    include/hvg_ompl/HVGPathSimplifier.h)

add_library(hvg_ompl ${HVG_OMPL_SOURCES} ${HVG_OMPL_HEADERS})
add_library(hvg::ompl ALIAS hvg_ompl)
set_target_properties(hvg_ompl PROPERTIES EXPORT_NAME ompl VERSION ${PROJECT_VERSION}
                                          SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(hvg_ompl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hvg_ompl PUBLIC hvg::hvg ompl::ompl)
hvg_warnings(hvg_ompl)

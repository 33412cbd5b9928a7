# ompl::ompl for OMPL 1.5 (Debian 12), which ships only a lower-case config with variables and no
# imported target. Expects find_package(ompl), Boost (filesystem serialization system) and Eigen3
# to have run: the build (the top-level CMakeLists.txt) and the installed hvgConfig.cmake include
# this file after finding them. OMPL's headers are SYSTEM so that they do not count against -Wall;
# they include Eigen, which is therefore linked here, with the plugin, and not with the engine.
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES
                                              "${OMPL_INCLUDE_DIRS}")
  target_include_directories(ompl::ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl::ompl INTERFACE ${OMPL_LIBRARIES} Boost::filesystem
                                             Boost::serialization Boost::system Eigen3::Eigen)
endif()

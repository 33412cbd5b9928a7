# OMPL 1.5 (Debian 12) ships only a lower-case config with variables and no imported target;
# wrap it in ompl::ompl. Its headers are marked SYSTEM so that they do not count against -Wall.
find_package(ompl REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem serialization system program_options)
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES
                                              "${OMPL_INCLUDE_DIRS}")
  target_include_directories(ompl::ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl::ompl INTERFACE ${OMPL_LIBRARIES} Boost::filesystem
                                             Boost::serialization Boost::system)
endif()

# cmake --install: headers, libraries, the hvg command line and its data, the CMake package
# (hvgConfig.cmake, targets hvg::hvg and, as the component "ompl", hvg::ompl), hvg.pc, and the
# licence, the third-party notice, the README and the changelog under share/doc/hvg.
include(CMakePackageConfigHelpers)
set(HVG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hvg)

install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/NOTICE ${PROJECT_SOURCE_DIR}/README.md
              ${PROJECT_SOURCE_DIR}/CHANGELOG.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The documentation's programs and set-ups (engine.cpp, ompl_rrtconnect.cpp, robot_maps.cpp, the
# find_package, pkg-config and add_subdirectory projects), to build against this install.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hvg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hvg EXPORT hvgTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT hvgTargets NAMESPACE hvg:: DESTINATION ${HVG_CMAKE_DIR})

if(TARGET hvg_ompl)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/plugins/include/hvg_ompl
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS hvg_ompl EXPORT hvgOmplTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT hvgOmplTargets NAMESPACE hvg:: DESTINATION ${HVG_CMAKE_DIR})
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/OmplTarget.cmake DESTINATION ${HVG_CMAKE_DIR}
          RENAME hvgOmplTarget.cmake)
endif()

if(TARGET hvg_cli)
  install(TARGETS hvg_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The demo's map and scenario, and the floor plan as an image and as a ROS map_server map (the
  # README's robot example and docs/examples/robot_maps.cpp run on it).
  install(FILES ${PROJECT_SOURCE_DIR}/data/Berlin_0_256.map ${PROJECT_SOURCE_DIR}/data/Berlin_0_256.map.scen
                ${PROJECT_SOURCE_DIR}/data/floorplan.png ${PROJECT_SOURCE_DIR}/data/floorplan.yaml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/hvg)
  # hvg(1), written by help2man from the program's own --help texts (scripts/man-page.sh).
  find_program(HVG_HELP2MAN help2man)
  if(HVG_HELP2MAN)
    set(HVG_MAN_PAGE ${PROJECT_BINARY_DIR}/man/hvg.1)
    add_custom_command(OUTPUT ${HVG_MAN_PAGE}.gz
                       COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
                       COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/man-page.sh $<TARGET_FILE:hvg_cli>
                               ${HVG_MAN_PAGE} ${PROJECT_SOURCE_DIR}/data
                       COMMAND gzip -9nf ${HVG_MAN_PAGE}
                       DEPENDS hvg_cli ${PROJECT_SOURCE_DIR}/scripts/man-page.sh
                       COMMENT "hvg(1) from hvg --help (help2man)" VERBATIM)
    add_custom_target(hvg_man ALL DEPENDS ${HVG_MAN_PAGE}.gz)
    install(FILES ${HVG_MAN_PAGE}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  else()
    message(STATUS "hvg: no help2man, so no man page for hvg (apt-get install help2man)")
  endif()
endif()

# A static engine carries its private link dependencies into the consumer's link.
get_target_property(HVG_LIBRARY_TYPE hvg TYPE)
if(HVG_LIBRARY_TYPE STREQUAL "STATIC_LIBRARY")
  set(HVG_STATIC ON)
else()
  set(HVG_STATIC OFF)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hvgConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/hvgConfig.cmake
                              INSTALL_DESTINATION ${HVG_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hvgConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hvgConfig.cmake ${PROJECT_BINARY_DIR}/hvgConfigVersion.cmake
        DESTINATION ${HVG_CMAKE_DIR})

# pkg-config: the engine (OMPL users are expected to use CMake, as OMPL's own package does).
set(HVG_PC_DEPS "-lmpfr -lgmp -lpng -lyaml-cpp -pthread")
if(HVG_STATIC)
  set(HVG_PC_LIBS "-L\${libdir} -lhvg ${HVG_PC_DEPS}")
  set(HVG_PC_LIBS_PRIVATE "")
else()
  set(HVG_PC_LIBS "-L\${libdir} -lhvg")
  set(HVG_PC_LIBS_PRIVATE "${HVG_PC_DEPS}")
endif()
# Relocatable: the prefix is found from the .pc file's own folder.
file(RELATIVE_PATH HVG_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" HVG_PC_TO_PREFIX "${HVG_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/hvg.pc.in ${PROJECT_BINARY_DIR}/hvg.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/hvg.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# cpack -G DEB: the install above as a Debian package (cmake/HvgPackage.cmake).
include(HvgPackage)

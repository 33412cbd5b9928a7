# cmake --install: headers, libraries, the hvg command line and its data, the CMake package
# (hvgConfig.cmake, targets hvg::hvg and, as the component "ompl", hvg::ompl), hvg.pc, and the
# licence with the README and changelog under share/doc/hvg.
include(CMakePackageConfigHelpers)
set(HVG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hvg)

install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
              ${PROJECT_SOURCE_DIR}/CHANGELOG.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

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
  install(FILES ${PROJECT_SOURCE_DIR}/data/Berlin_0_256.map ${PROJECT_SOURCE_DIR}/data/Berlin_0_256.map.scen
                ${PROJECT_SOURCE_DIR}/data/floorplan.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/hvg)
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

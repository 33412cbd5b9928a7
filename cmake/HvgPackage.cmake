# cpack -G DEB (after the build): the install of cmake/HvgInstall.cmake as hvg_<version>_<arch>.deb,
# prefix /usr. Run-time dependencies come from dpkg-shlibdeps on the packaged programs and shared
# libraries; the packages a program building against hvg needs are named here (docs/install.md).
set(CPACK_PACKAGE_NAME hvg)
set(CPACK_PACKAGE_VENDOR "the hvg authors")
set(CPACK_PACKAGE_CONTACT "the hvg authors")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Euclidean-shortest paths from grid paths (homotopic visibility graph)")
set(CPACK_PACKAGE_DESCRIPTION
    "hvg tautens a grid path, or any valid 2D polyline on an occupancy grid, with the Homotopic
Visibility Graph (Senthil Kumar, Aine, Likhachev, AAAI 2021). The package holds the command line
hvg (plan, scen, gen, demo) with its man page and data, the C++17 engine library (hvg::hvg), the
OMPL plugin (hvg::ompl), their headers, a CMake package and hvg.pc, and the Python module hvg.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# A static engine passes its private link dependencies to every program that links it.
set(HVG_DEB_DEV_DEPENDS "libcgal-dev (>= 5.5), libgmp-dev, libmpfr-dev, libboost-dev, libpng-dev, libyaml-cpp-dev")
if(HVG_STATIC)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${HVG_DEB_DEV_DEPENDS}")
endif()
# The OMPL plugin's headers include OMPL's (and Eigen's); only hvg::ompl users need them.
if(TARGET hvg_ompl)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
      "libompl-dev (>= 1.5), libeigen3-dev, libboost-filesystem-dev, libboost-serialization-dev, libboost-system-dev")
endif()
# The Python module (python/) imports numpy.
if(TARGET hvg_python)
  list(APPEND CPACK_DEBIAN_PACKAGE_RECOMMENDS python3-numpy)
  list(JOIN CPACK_DEBIAN_PACKAGE_RECOMMENDS ", " CPACK_DEBIAN_PACKAGE_RECOMMENDS)
endif()
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build[^/]*/" "/bench/results/")
include(CPack)

cmake_minimum_required(VERSION 3.18)
project(hvg VERSION 0.1.0 DESCRIPTION "Homotopic visibility graph post-processing of grid paths"
        LANGUAGES C CXX)

# As a subproject (add_subdirectory, FetchContent) hvg builds its libraries only and leaves the
# parent's cache, build type and output folders alone.
if(NOT DEFINED PROJECT_IS_TOP_LEVEL)  # CMake < 3.21
  string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" PROJECT_IS_TOP_LEVEL)
endif()
set(HVG_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
if(HVG_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# CGAL asks for this; hvg does not rely on CGAL's default rounding mode checks in Release. Its
# end-of-configuration hook would warn in a parent project about the parent's build type.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
set(CGAL_SKIP_CMAKE_HOOKS TRUE)

# Tests, benchmarks and demos default to ON only when hvg is the top-level project (and the tests
# only if BUILD_TESTING, CTest's switch, is not OFF).
set(HVG_TESTS_DEFAULT ${HVG_TOP_LEVEL})
if(DEFINED BUILD_TESTING AND NOT BUILD_TESTING)
  set(HVG_TESTS_DEFAULT OFF)
endif()
option(HVG_BUILD_OMPL "Build the OMPL plugin (plugins/)" ON)
option(HVG_BUILD_TESTS "Build the GoogleTest suite (test/)" ${HVG_TESTS_DEFAULT})
option(HVG_BUILD_DEMOS "Build the hvg command line (apps/) and the demos (demos/)" ${HVG_TOP_LEVEL})
option(HVG_BUILD_BENCH "Build the benchmarks (bench/)" ${HVG_TOP_LEVEL})
option(HVG_INSTALL "Install the libraries, headers, CMake package and pkg-config file"
       ${HVG_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(HvgWarnings)
include(HvgSanitizers)

find_package(Threads REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)

# Where the read-only benchmark maps live (../shared/maps beside the checkout by default).
set(HVG_SHARED_MAPS_DIR "${PROJECT_SOURCE_DIR}/../shared/maps" CACHE PATH
    "Folder of MovingAI maps used by tests and benchmarks")

add_subdirectory(src)
if(HVG_BUILD_OMPL)
  # Found here, not in plugins/, so that the imported targets are seen by every user of hvg::ompl.
  find_package(ompl REQUIRED)
  find_package(Boost 1.74 REQUIRED COMPONENTS filesystem serialization system)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  include(OmplTarget)
  add_subdirectory(plugins)
endif()
if(HVG_BUILD_DEMOS)
  add_subdirectory(demos)
  add_subdirectory(apps)
endif()
# The Python module (python/, docs/python.md): on when pybind11 is found, built for Debian's
# /usr/bin/python3 (which has python3-numpy) unless Python_EXECUTABLE names another.
if(HVG_TOP_LEVEL OR HVG_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the hvg module is built for")
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
option(HVG_PYTHON "Build the Python module (python/; needs pybind11-dev)" ${pybind11_FOUND})
if(HVG_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "HVG_PYTHON needs pybind11 (apt-get install pybind11-dev)")
  endif()
  add_subdirectory(python)
endif()
if(HVG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
include(HvgDoc)
if(HVG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(test)
endif()
if(HVG_FUZZ)
  add_subdirectory(test/fuzz)
endif()
if(HVG_INSTALL)
  include(HvgInstall)
endif()

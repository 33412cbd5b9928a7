cmake_minimum_required(VERSION 3.18)
project(hvg VERSION 0.1.0 DESCRIPTION "Homotopic visibility graph post-processing of grid paths"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# CGAL asks for this; hvg does not rely on CGAL's default rounding mode checks in Release.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

option(HVG_BUILD_OMPL "Build the OMPL plugin (plugins/)" ON)
option(HVG_BUILD_TESTS "Build the GoogleTest suite (test/)" ON)
option(HVG_BUILD_DEMOS "Build the demos and the hvg command line (demos/)" ON)
option(HVG_BUILD_BENCH "Build the benchmarks (bench/)" ON)
option(HVG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(HvgWarnings)

find_package(Threads REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(HVG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the read-only benchmark maps live (../shared/maps beside the checkout by default).
set(HVG_SHARED_MAPS_DIR "${PROJECT_SOURCE_DIR}/../shared/maps" CACHE PATH
    "Folder of MovingAI maps used by tests and benchmarks")

add_subdirectory(src)
if(HVG_BUILD_OMPL)
  include(OmplTarget)
  add_subdirectory(plugins)
endif()
if(HVG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(test)
endif()
if(HVG_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
if(HVG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

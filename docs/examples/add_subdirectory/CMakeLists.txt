cmake_minimum_required(VERSION 3.18)
project(app LANGUAGES CXX)
add_subdirectory(hvg EXCLUDE_FROM_ALL)  # a copy of hvg (git submodule, FetchContent, ...)
add_executable(app main.cpp)
target_link_libraries(app PRIVATE hvg::hvg)  # or hvg::ompl

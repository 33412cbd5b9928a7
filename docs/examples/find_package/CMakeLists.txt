cmake_minimum_required(VERSION 3.18)
project(app LANGUAGES CXX)
find_package(hvg 0.1 REQUIRED COMPONENTS ompl)  # -DCMAKE_PREFIX_PATH=<prefix> if not in /usr/local
add_executable(app main.cpp)
target_link_libraries(app PRIVATE hvg::ompl)  # hvg::hvg for the engine alone

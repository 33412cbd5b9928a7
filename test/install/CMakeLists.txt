# What a user of hvg sees: the docs' code, the installed package, the API reference.

# Every C++ block of README.md and docs/*.md is a file of docs/examples/, included verbatim
# (docs_test checks that); the programs are built here with the project's warnings and run.
hvg_add_test(docs_test LABEL docs SOURCES docs_test.cpp)
add_executable(example_engine ${PROJECT_SOURCE_DIR}/docs/examples/engine.cpp)
target_link_libraries(example_engine PRIVATE hvg::hvg)
hvg_warnings(example_engine)
add_test(NAME example_engine COMMAND example_engine WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(example_engine PROPERTIES LABELS docs)
if(HVG_BUILD_OMPL)
  add_executable(example_ompl_rrtconnect ${PROJECT_SOURCE_DIR}/docs/examples/ompl_rrtconnect.cpp)
  target_link_libraries(example_ompl_rrtconnect PRIVATE hvg::ompl)
  hvg_warnings(example_ompl_rrtconnect)
  add_test(NAME example_ompl_rrtconnect COMMAND example_ompl_rrtconnect
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_ompl_rrtconnect PROPERTIES LABELS docs)
  add_executable(example_ompl_robots ${PROJECT_SOURCE_DIR}/docs/examples/ompl_robots.cpp)
  target_link_libraries(example_ompl_robots PRIVATE hvg::ompl)
  hvg_warnings(example_ompl_robots)
  add_test(NAME example_ompl_robots COMMAND example_ompl_robots WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_ompl_robots PROPERTIES LABELS docs)
  add_executable(example_ompl_batch ${PROJECT_SOURCE_DIR}/docs/examples/ompl_batch.cpp)
  target_link_libraries(example_ompl_batch PRIVATE hvg::ompl)
  hvg_warnings(example_ompl_batch)
  add_test(NAME example_ompl_batch COMMAND example_ompl_batch WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_ompl_batch PROPERTIES LABELS docs)
  add_executable(example_robot_maps ${PROJECT_SOURCE_DIR}/docs/examples/robot_maps.cpp)
  target_link_libraries(example_robot_maps PRIVATE hvg::ompl)
  hvg_warnings(example_robot_maps)
  add_test(NAME example_robot_maps COMMAND example_robot_maps WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(example_robot_maps PROPERTIES LABELS docs)
endif()

# The three routes of README "Use it from your project", as outside projects, with the build's
# generator, compilers and compiler launcher (ccache, when the build uses it).
if(HVG_INSTALL AND HVG_BUILD_OMPL AND HVG_BUILD_DEMOS)
  add_test(NAME outside_projects
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outside_projects.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/outside)
  set_tests_properties(outside_projects PROPERTIES
    LABELS install TIMEOUT 900
    ENVIRONMENT "HVG_GENERATOR=${CMAKE_GENERATOR};CC=${CMAKE_C_COMPILER};CXX=${CMAKE_CXX_COMPILER};HVG_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()

# The Python package installed both ways of docs/python.md (cmake --install, pip), used from
# outside the source tree.
if(TARGET hvg_python AND NOT HVG_SANITIZE AND NOT HVG_TSAN)
  add_test(NAME python_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_install.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python_install
                   ${Python_EXECUTABLE})
  set_tests_properties(python_install PROPERTIES
    LABELS install TIMEOUT 900 ENVIRONMENT "HVG_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()

# The API reference builds without a warning (every public member documented).
if(TARGET doc)
  add_test(NAME doc COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target doc)
  set_tests_properties(doc PROPERTIES LABELS docs)
endif()

# The project's text speaks of what the code does, not of how it was made (scripts/check.sh
# --words, docs/testing.md "Static checks"); history_words_test checks that the check can fail.
add_test(NAME history_words COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check.sh --words
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME history_words_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/history_words_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/history_words)
set_tests_properties(history_words history_words_test PROPERTIES LABELS install)

# The hvg command line (bin/hvg): plan, scen, gen, demo.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

set(HVG_CLI_SOURCES
    hvg/cli.cpp
    hvg/demo.cpp
    hvg/gen.cpp
    hvg/main.cpp
    hvg/output.cpp
    hvg/plan.cpp
    hvg/query.cpp
    hvg/robot.cpp
    hvg/scen.cpp)
add_executable(hvg_cli ${HVG_CLI_SOURCES})
set_target_properties(hvg_cli PROPERTIES OUTPUT_NAME hvg)
target_link_libraries(hvg_cli PRIVATE hvg::hvg hvg_render nlohmann_json::nlohmann_json CLI11::CLI11)
# The bundled data: <prefix>/share/hvg beside an installed bin/hvg, else the source tree's data/.
file(RELATIVE_PATH HVG_DATA_FROM_BIN "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/hvg")
target_compile_definitions(hvg_cli PRIVATE HVG_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                           HVG_DATA_FROM_BIN="${HVG_DATA_FROM_BIN}"
                                           HVG_VERSION="${PROJECT_VERSION}")
file(RELATIVE_PATH HVG_LIB_FROM_BIN "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(hvg_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${HVG_LIB_FROM_BIN}")
hvg_warnings(hvg_cli)

# doc: the API reference with Doxygen (Debian's doxygen), warnings as errors; build/doc/html.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(HVG_DOC_DIR ${PROJECT_BINARY_DIR}/doc)
  configure_file(${PROJECT_SOURCE_DIR}/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/Doxyfile
                    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                    COMMENT "API reference (Doxygen) in ${HVG_DOC_DIR}/html" VERBATIM)
endif()

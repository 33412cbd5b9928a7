# The Python module `hvg` (docs/python.md): the extension hvg._hvg (pybind11) and the package
# python/hvg/, assembled in <build>/python/hvg so that PYTHONPATH=<build>/python imports it, and
# installed into the interpreter's site-packages (HVG_PYTHON_INSTALL_DIR, below the prefix).

# The extension links the engine's static library into a shared object.
set_target_properties(hvg PROPERTIES POSITION_INDEPENDENT_CODE ON)
# As -fPIE: no interposition of the engine's own functions, so PIC costs no inlining.
target_compile_options(hvg PRIVATE -fno-semantic-interposition)

# NO_EXTRAS: no link-time optimisation or stripping (the engine's library is built without).
pybind11_add_module(hvg_python MODULE NO_EXTRAS
                    src/module.cpp
                    src/convert.cpp
                    src/grid.cpp
                    src/planning.cpp)
set_target_properties(hvg_python PROPERTIES
  OUTPUT_NAME _hvg
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/hvg)
target_link_libraries(hvg_python PRIVATE hvg::hvg)
hvg_warnings(hvg_python)

# The pure-Python part, copied beside the extension at build time.
set(HVG_PYTHON_FILES __init__.py _hvg.pyi py.typed)
set(_hvg_py_outputs)
foreach(f ${HVG_PYTHON_FILES})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/hvg/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/hvg/${f}
                             ${CMAKE_BINARY_DIR}/python/hvg/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hvg/${f})
  list(APPEND _hvg_py_outputs ${CMAKE_BINARY_DIR}/python/hvg/${f})
endforeach()
add_custom_target(hvg_python_files ALL DEPENDS ${_hvg_py_outputs})
add_dependencies(hvg_python hvg_python_files)

# Where `cmake --install` puts the package: the interpreter's site-packages below the prefix
# (Debian: lib/python3.X/dist-packages, which /usr/local's python3 reads).
if(NOT DEFINED HVG_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c
            "import sysconfig as s; v={'base':'@','platbase':'@'}; p=s.get_path('platlib', vars=v); print(p.replace('@/local/','').replace('@/',''))"
    OUTPUT_VARIABLE _hvg_site OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(HVG_PYTHON_INSTALL_DIR ${_hvg_site} CACHE STRING
      "Folder below the install prefix for the hvg Python package")
endif()
install(TARGETS hvg_python LIBRARY DESTINATION ${HVG_PYTHON_INSTALL_DIR}/hvg COMPONENT python)
foreach(f ${HVG_PYTHON_FILES})
  install(FILES hvg/${f} DESTINATION ${HVG_PYTHON_INSTALL_DIR}/hvg COMPONENT python)
endforeach()


# The Python module `rgeso` (docs/python.md): one function per subcommand, on the
# library's runs (io/commands.h) as the CLI. Built when the top-level CMakeLists finds
# Python 3 and pybind11 (RGESO_PYTHON).
pybind11_add_module(rgeso_python module.cpp json_to_python.cpp json_to_python.h)
set_target_properties(rgeso_python PROPERTIES OUTPUT_NAME rgeso)
target_link_libraries(rgeso_python PRIVATE rgeso_io rgeso_warnings rgeso_codegen)

# Installed where that Python finds modules for the install prefix: its platlib
# relative to the scheme's data directory (the prefix of the scheme), e.g.
# lib/python3.11/dist-packages on Debian, lib/python3.11/site-packages elsewhere.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))"
  OUTPUT_VARIABLE _platlib OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0 OR _platlib STREQUAL "" OR _platlib MATCHES "^\\.\\.")
  message(FATAL_ERROR "cannot find the platlib path of ${Python3_EXECUTABLE} (got '${_platlib}')")
endif()
set(RGESO_PYTHON_INSTALL_DIR ${_platlib} CACHE STRING "Install directory of the Python module, relative to the prefix")
install(TARGETS rgeso_python LIBRARY DESTINATION ${RGESO_PYTHON_INSTALL_DIR})

# Finds what the Python module (apps/python) needs: Python 3 with its development files
# and numpy (the module's results are numpy arrays), then pybind11; sets RGESO_PYTHON
# and RGESO_PYTHON_INSTALL_DIR (where the module is installed, relative to the prefix).
#
# An interpreter without numpy that comes first on PATH (a pyenv or conda python3) is
# passed over for the system's (found without PATH: /usr/bin/python3 with Debian's
# python3-numpy), unless Python3_EXECUTABLE was given.
set(RGESO_PYTHON OFF)
set(_rgeso_python_given OFF)
if(DEFINED Python3_EXECUTABLE)
  set(_rgeso_python_given ON)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND AND NOT _rgeso_python_given)
  if(Python3_EXECUTABLE)
    message(STATUS "Python module rgeso: ${Python3_EXECUTABLE} has no numpy; trying the system's python3")
  endif()
  get_cmake_property(_rgeso_cache CACHE_VARIABLES)
  foreach(_v IN LISTS _rgeso_cache)
    if(_v MATCHES "^_Python3_")
      unset(${_v} CACHE)
    endif()
  endforeach()
  unset(Python3_EXECUTABLE)
  set(CMAKE_FIND_USE_SYSTEM_ENVIRONMENT_PATH OFF)
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  unset(CMAKE_FIND_USE_SYSTEM_ENVIRONMENT_PATH)
endif()
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(RGESO_PYTHON ON)
  # Installed where that Python finds modules for the install prefix: its platlib
  # relative to the scheme's data directory (the prefix of the scheme), e.g.
  # lib/python3.11/dist-packages on Debian, lib/python3.11/site-packages elsewhere.
  # -DRGESO_PYTHON_INSTALL_DIR=DIR (relative to the prefix) overrides it.
  if(NOT RGESO_PYTHON_INSTALL_DIR)
    execute_process(
      COMMAND ${Python3_EXECUTABLE} -c
              "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))"
      OUTPUT_VARIABLE RGESO_PYTHON_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0 OR RGESO_PYTHON_INSTALL_DIR STREQUAL "" OR RGESO_PYTHON_INSTALL_DIR MATCHES "^\\.\\.")
      message(FATAL_ERROR "cannot find the platlib path of ${Python3_EXECUTABLE} (got '${RGESO_PYTHON_INSTALL_DIR}')")
    endif()
  endif()
  message(STATUS "Python module rgeso: built for ${Python3_EXECUTABLE} (${Python3_VERSION}), installed to <prefix>/${RGESO_PYTHON_INSTALL_DIR}")
else()
  message(STATUS "Python module rgeso: not built (needs python3-dev, python3-numpy and pybind11-dev)")
endif()

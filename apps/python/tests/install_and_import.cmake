# ctest `python.install`: installs the build tree into a fresh temporary prefix (as
# tests/consumer/install_and_build.cmake does) and imports the Python module from the
# directory it was installed to (check_installed.py), away from the build tree.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DPYTHON=... -DMODULE_DIR=... -DCHECK=... -P install_and_import.cmake
foreach(v BUILD_DIR WORK_DIR PYTHON MODULE_DIR CHECK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_and_import.cmake: ${v} not given")
  endif()
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/../../../cmake/RgesoScriptRun.cmake)
set(RUN_DIRECTORY ${WORK_DIR})

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
file(GLOB _module ${prefix}/${MODULE_DIR}/rgeso*.so)
if(NOT _module)
  message(FATAL_ERROR "the Python module is not installed in ${prefix}/${MODULE_DIR}")
endif()
# Without the build tree's PYTHONPATH: the check puts the installed directory on sys.path.
run(${CMAKE_COMMAND} -E env --unset=PYTHONPATH ${PYTHON} ${CHECK} ${prefix} ${MODULE_DIR})
message("${run_output}")

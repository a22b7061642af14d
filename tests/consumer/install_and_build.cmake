# ctest `install.consumer`: installs the build tree into a fresh temporary prefix,
# checks the installed layout, then configures, builds and runs tests/consumer/
# against that prefix only (no build tree, no package registry).
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DSOURCE_DIR=... -DCXX=... [-DBUILD_TYPE=...]
#         [-DLAUNCHER=...] -P install_and_build.cmake
foreach(v BUILD_DIR WORK_DIR SOURCE_DIR CXX)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_and_build.cmake: ${v} not given")
  endif()
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/RgesoScriptRun.cmake)

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

foreach(f bin/rgeso-tune
          share/rgeso-tune/examples/vcm_paper.json
          share/doc/rgeso-tune/README.md
          share/doc/rgeso-tune/architecture.md
          include/rgeso/observer/analysis.h
          include/rgeso/algebra/polynomial.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()
file(GLOB _config ${prefix}/lib*/cmake/rgeso/rgesoConfig.cmake)
if(NOT _config)
  message(FATAL_ERROR "no rgesoConfig.cmake under ${prefix}/lib*/cmake/rgeso")
endif()
# The installed CLI runs (and is the installed one).
run(${prefix}/bin/rgeso-tune --version)
if(NOT run_output MATCHES "^rgeso-tune ")
  message(FATAL_ERROR "installed rgeso-tune --version printed: ${run_output}")
endif()

set(configure_args -S ${SOURCE_DIR}/tests/consumer -B ${consumer_build}
    -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON
    -DCMAKE_FIND_PACKAGE_NO_SYSTEM_PACKAGE_REGISTRY=ON)
# The areas the package must export: every directory of src/ with a CMakeLists.txt.
file(GLOB _area_lists RELATIVE ${SOURCE_DIR}/src ${SOURCE_DIR}/src/*/CMakeLists.txt)
set(expected_areas)
foreach(f IN LISTS _area_lists)
  get_filename_component(_area ${f} DIRECTORY)
  list(APPEND expected_areas ${_area})
endforeach()
string(REPLACE ";" "," _expected_arg "${expected_areas}")
list(APPEND configure_args "-DEXPECTED_AREAS=${_expected_arg}")
if(BUILD_TYPE)
  list(APPEND configure_args -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
endif()
if(LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run(${CMAKE_COMMAND} ${configure_args})
string(FIND "${run_output}" "rgeso found in ${prefix}/" _at)
if(_at EQUAL -1)
  message(FATAL_ERROR "the consumer did not find rgeso in ${prefix}:\n${run_output}")
endif()
run(${CMAKE_COMMAND} --build ${consumer_build})
run(${consumer_build}/consumer)
message("${run_output}")

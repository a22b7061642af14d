cmake_minimum_required(VERSION 3.16)
project(rgeso-tune VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# compile_commands.json for clang-tidy and editors (docs/architecture.md, Tooling).
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RGESO_BUILD_TESTS "Build the unit and CLI tests" ON)
option(RGESO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RGESO_BUILD_PYTHON "Build the Python module rgeso (apps/python) when pybind11 is found" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(RgesoSanitize)
include(RgesoArea)

# Every dependency is a Debian package (README, docs/dependencies.md). The installed
# package finds the same ones again (cmake/rgesoConfig.cmake.in).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
find_package(Threads REQUIRED)

# Warnings apply to our targets only (added per target through this interface; not
# exported, so consumers of the installed package do not inherit them).
add_library(rgeso_warnings INTERFACE)
target_compile_options(rgeso_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null)
# Complex division inline with Smith's range reduction instead of libgcc's __divdc3,
# which adds a recovery of NaN + iNaN results from infinite operands (docs/performance.md,
# "Complex arithmetic"): frequency responses are 7 % of a tune in that call alone. A
# non-finite response is an error wherever it is used, so the recovery buys nothing.
# Like the warnings, added per target and not exported.
add_library(rgeso_codegen INTERFACE)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fcx-fortran-rules RGESO_HAVE_CX_FORTRAN_RULES)
if(RGESO_HAVE_CX_FORTRAN_RULES)
  target_compile_options(rgeso_codegen INTERFACE -fcx-fortran-rules)
endif()

# The Python module (apps/python, docs/python.md) is built when Python 3 with its
# development files and numpy, and pybind11, are found (cmake/RgesoPython.cmake; Debian:
# python3-dev, python3-numpy, pybind11-dev). It is a
# shared object that links the library areas, so they are then compiled
# position-independent; -fno-semantic-interposition keeps the code the calls between
# them get as without -fPIC (nothing interposes the library's functions).
# Not with sanitizers: a Python interpreter cannot load an instrumented module without
# the sanitizer run-time preloaded.
set(RGESO_PYTHON OFF)
if(RGESO_BUILD_PYTHON AND RGESO_SANITIZE)
  message(STATUS "Python module rgeso: not built with RGESO_SANITIZE")
elseif(RGESO_BUILD_PYTHON)
  include(RgesoPython)
endif()
if(RGESO_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  check_cxx_compiler_flag(-fno-semantic-interposition RGESO_HAVE_NO_SEMANTIC_INTERPOSITION)
  if(RGESO_HAVE_NO_SEMANTIC_INTERPOSITION)
    target_compile_options(rgeso_codegen INTERFACE -fno-semantic-interposition)
  endif()
endif()

add_subdirectory(src)
add_subdirectory(apps)

# Installed tree: bin/rgeso-tune, the library areas and their headers as the CMake
# package `rgeso` (find_package(rgeso) -> one target rgeso::<area> per area of src/, listed
# in rgeso_AREAS), the shipped
# configs as examples and the docs.
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rgeso-tune/examples FILES_MATCHING PATTERN "*.json")
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
install(FILES README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

include(CMakePackageConfigHelpers)
set(RGESO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rgeso)
install(EXPORT rgesoTargets NAMESPACE rgeso:: DESTINATION ${RGESO_CMAKE_DIR})
get_property(RGESO_AREAS GLOBAL PROPERTY RGESO_AREAS)
configure_package_config_file(cmake/rgesoConfig.cmake.in ${PROJECT_BINARY_DIR}/rgesoConfig.cmake
                              INSTALL_DESTINATION ${RGESO_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rgesoConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rgesoConfig.cmake ${PROJECT_BINARY_DIR}/rgesoConfigVersion.cmake
        DESTINATION ${RGESO_CMAKE_DIR})

if(RGESO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

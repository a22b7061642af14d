# A program outside rgeso-tune that uses the installed package: configured and built
# by tests/consumer/install_and_build.cmake (ctest `install.consumer`) against a
# temporary install prefix, never against the build tree.
cmake_minimum_required(VERSION 3.16)
project(rgeso_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rgeso 0.1 REQUIRED)
message(STATUS "rgeso found in ${rgeso_DIR}")

# Every library area is exported: EXPECTED_AREAS is the list of src/ directories with a
# CMakeLists.txt, comma-separated (install_and_build.cmake reads it from the source
# tree), so an area missing from the package, or from its rgeso_AREAS list, fails here.
if(NOT EXPECTED_AREAS)
  message(FATAL_ERROR "EXPECTED_AREAS not given")
endif()
string(REPLACE "," ";" EXPECTED_AREAS "${EXPECTED_AREAS}")
foreach(area IN LISTS EXPECTED_AREAS)
  if(NOT TARGET rgeso::${area})
    message(FATAL_ERROR "the rgeso package has no target rgeso::${area}")
  endif()
  if(NOT area IN_LIST rgeso_AREAS)
    message(FATAL_ERROR "rgeso_AREAS (${rgeso_AREAS}) does not list ${area}")
  endif()
endforeach()
list(LENGTH EXPECTED_AREAS _expected)
list(LENGTH rgeso_AREAS _listed)
if(NOT _expected EQUAL _listed)
  message(FATAL_ERROR "rgeso_AREAS (${rgeso_AREAS}) is not the list of src/ areas (${EXPECTED_AREAS})")
endif()

add_executable(consumer main.cpp)
# rgeso::tuning and rgeso::io are linked as well (not only the observer the program
# calls) so the build checks that their dependencies (Ipopt, NLopt through pkg-config,
# nlohmann-json) are found through the package.
target_link_libraries(consumer PRIVATE rgeso::observer rgeso::tuning rgeso::io)

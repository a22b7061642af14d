# A program outside rgeso-tune that uses the installed package: configured and built
# by tests/consumer/install_and_build.cmake (ctest `install.consumer`) against a
# temporary install prefix, never against the build tree.
cmake_minimum_required(VERSION 3.16)
project(rgeso_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rgeso 0.1 REQUIRED)
message(STATUS "rgeso found in ${rgeso_DIR}")

# Every library area is exported.
foreach(area algebra lti observer robust tuning estimation io)
  if(NOT TARGET rgeso::${area})
    message(FATAL_ERROR "the rgeso package has no target rgeso::${area}")
  endif()
endforeach()

add_executable(consumer main.cpp)
# rgeso::tuning and rgeso::io are linked as well (not only the observer the program
# calls) so the build checks that their dependencies (Ipopt, NLopt through pkg-config,
# nlohmann-json) are found through the package.
target_link_libraries(consumer PRIVATE rgeso::observer rgeso::tuning rgeso::io)

# The libFuzzer target (tests/fuzz/config_fuzzer.cpp), built only with -DRGESO_FUZZ=ON and
# clang. Configure the whole tree with coverage instrumentation for the library too:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DRGESO_FUZZ=ON \
#         -DRGESO_SANITIZE="address;undefined" -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link \
#         -DRGESO_BUILD_BENCHMARKS=OFF
#   cmake --build build-fuzz -j2 --target config_fuzzer
# The preset `fuzz` (CMakePresets.json) is the same configure line: cmake --preset fuzz &&
# cmake --build --preset fuzz. .ci/run runs it for 60 s on a copy of configs/ and
# tests/fuzz/corpus/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RGESO_FUZZ=ON needs clang (libFuzzer); CMAKE_CXX_COMPILER is ${CMAKE_CXX_COMPILER_ID}")
endif()
add_executable(config_fuzzer config_fuzzer.cpp)
target_link_libraries(config_fuzzer PRIVATE rgeso_io rgeso_warnings)
target_compile_options(config_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(config_fuzzer PRIVATE -fsanitize=fuzzer)
rgeso_executable_sanitizer_defaults(config_fuzzer)

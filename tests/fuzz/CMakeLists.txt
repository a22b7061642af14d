# The fuzz target's function (fuzz_input.cpp: one config text through every stage its
# sections allow) and two drivers:
#  - fuzz_replay (every build): the ctest fuzz.replay replays tests/fuzz/corpus/ and
#    configs/ through it, so the release and debug suites keep the corpus' findings fixed;
#  - config_fuzzer, the libFuzzer target, built only with -DRGESO_FUZZ=ON and clang.
#    Configure the whole tree with coverage instrumentation for the library too:
#      cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DRGESO_FUZZ=ON \
#            -DRGESO_SANITIZE="address;undefined" -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link \
#            -DRGESO_BUILD_BENCHMARKS=OFF
#      cmake --build build-fuzz -j2 --target config_fuzzer
#    The preset `fuzz` (CMakePresets.json) is the same configure line: cmake --preset fuzz &&
#    cmake --build --preset fuzz. .ci/run runs it for 60 s on a copy of configs/ and
#    tests/fuzz/corpus/.
add_library(rgeso_fuzz_input STATIC fuzz_input.cpp fuzz_input.h)
target_link_libraries(rgeso_fuzz_input PUBLIC rgeso_io PRIVATE rgeso_warnings)

add_executable(fuzz_replay fuzz_replay.cpp)
target_link_libraries(fuzz_replay PRIVATE rgeso_fuzz_input rgeso_warnings)
rgeso_executable_sanitizer_defaults(fuzz_replay)
# --max-seconds 10: the fuzzer's -timeout in .ci/run; --every-stage: the seeds reach an
# answer of every stage.
add_test(NAME fuzz.replay
         COMMAND fuzz_replay --max-seconds 10 --every-stage ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus
                 ${PROJECT_SOURCE_DIR}/configs)
set_tests_properties(fuzz.replay PROPERTIES LABELS fuzz TIMEOUT 600)

if(RGESO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RGESO_FUZZ=ON needs clang (libFuzzer); CMAKE_CXX_COMPILER is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_executable(config_fuzzer config_fuzzer.cpp)
  target_link_libraries(config_fuzzer PRIVATE rgeso_fuzz_input rgeso_warnings)
  target_compile_options(config_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(config_fuzzer PRIVATE -fsanitize=fuzzer)
  rgeso_executable_sanitizer_defaults(config_fuzzer)
endif()

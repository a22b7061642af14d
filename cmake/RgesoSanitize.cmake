# RGESO_SANITIZE: build every target (library, CLI, tests, benchmarks) with sanitizers.
# Values: "" (off), "address", "undefined", or "address;undefined" (a CMake list; on the
# command line quote it: -DRGESO_SANITIZE="address;undefined"). GCC and Clang only.
set(RGESO_SANITIZE "" CACHE STRING "Sanitizers for every target: address, undefined or address;undefined")
set_property(CACHE RGESO_SANITIZE PROPERTY STRINGS "" "address" "undefined" "address;undefined")

set(RGESO_SANITIZER_FLAGS "")
set(RGESO_SANITIZER_LINK_FLAGS "")
if(RGESO_SANITIZE)
  foreach(_san IN LISTS RGESO_SANITIZE)
    if(NOT _san MATCHES "^(address|undefined)$")
      message(FATAL_ERROR "RGESO_SANITIZE: '${_san}' is not a supported sanitizer (use address, undefined or address;undefined)")
    endif()
  endforeach()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "RGESO_SANITIZE needs GCC or Clang (compiler is ${CMAKE_CXX_COMPILER_ID})")
  endif()
  list(JOIN RGESO_SANITIZE "," _sanitizers)
  # Any finding stops the program (no recovery), so a test cannot pass over it.
  set(RGESO_SANITIZER_FLAGS -fsanitize=${_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${RGESO_SANITIZER_FLAGS})
  set(RGESO_SANITIZER_LINK_FLAGS -fsanitize=${_sanitizers})
  add_link_options(${RGESO_SANITIZER_LINK_FLAGS})
  message(STATUS "rgeso: sanitizers ${_sanitizers}")
endif()

# Run-time options for every test ctest runs (and the CLI they start, which inherits
# the environment). A sanitizer finding exits with 86, an exit code the CLI never uses
# (0-3), so a CLI test expecting 1 cannot mistake a finding for a verdict. Leaks found
# by LeakSanitizer fail the test as well.
set(RGESO_SANITIZER_TEST_ENVIRONMENT
    "ASAN_OPTIONS=exitcode=86:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1"
    "UBSAN_OPTIONS=exitcode=86:print_stacktrace=1:halt_on_error=1")

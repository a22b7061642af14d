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

# rgeso_executable_sanitizer_defaults(TARGET): in a sanitizer build, compiles
# cmake/sanitizer_defaults.cpp into the executable TARGET: the run-time options (exit
# status 86 on any finding, LeakSanitizer on) hold whoever starts the program, ctest,
# a developer or a CLI test's child process. No-op otherwise.
function(rgeso_executable_sanitizer_defaults target)
  if(RGESO_SANITIZE)
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/sanitizer_defaults.cpp)
  endif()
endfunction()

# rgeso_add_area(NAME SOURCES ... HEADERS ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
#
# One library area of src/: the static library rgeso_<NAME>, its alias rgeso::<NAME>
# (the name consumers of the installed package use), includes relative to src/ in the
# build tree and to include/rgeso in the installed tree, the project's warnings, and
# install rules for the library and its headers (include/rgeso/<NAME>/). Sources and
# headers are listed explicitly, one per line, in each area's CMakeLists.txt. Each area is
# recorded in the global property RGESO_AREAS (the package config's rgeso_AREAS).
function(rgeso_add_area name)
  cmake_parse_arguments(PARSE_ARGV 1 A "" "" "SOURCES;HEADERS;PUBLIC_LIBS;PRIVATE_LIBS")
  if(NOT A_SOURCES)
    message(FATAL_ERROR "rgeso_add_area(${name}): no SOURCES")
  endif()
  set(_target rgeso_${name})
  add_library(${_target} ${A_SOURCES} ${A_HEADERS})
  add_library(rgeso::${name} ALIAS ${_target})
  set_target_properties(${_target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME rgeso_${name})
  target_include_directories(${_target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rgeso>)
  target_link_libraries(${_target} PUBLIC ${A_PUBLIC_LIBS} PRIVATE ${A_PRIVATE_LIBS} $<BUILD_INTERFACE:rgeso_warnings> $<BUILD_INTERFACE:rgeso_codegen>)
  if(RGESO_SANITIZER_LINK_FLAGS)
    # An instrumented static library needs the sanitizer run-time in whatever links it.
    target_link_options(${_target} INTERFACE ${RGESO_SANITIZER_LINK_FLAGS})
  endif()
  install(TARGETS ${_target} EXPORT rgesoTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${A_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rgeso/${name})
  # The package config lists every area from this property (rgeso_AREAS), so the list
  # cannot fall behind src/.
  set_property(GLOBAL APPEND PROPERTY RGESO_AREAS ${name})
endfunction()

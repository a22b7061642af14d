# The CLI: one file per subcommand (cmd_*.cpp), registered through the RGESO_COMMANDS list of commands.h.
add_executable(rgeso-tune
  app.cpp
  cmd_anf.cpp
  cmd_bsf.cpp
  cmd_compare.cpp
  cmd_dob.cpp
  cmd_export.cpp
  cmd_margins.cpp
  cmd_merge.cpp
  cmd_robust.cpp
  cmd_schema.cpp
  cmd_simulate.cpp
  cmd_table.cpp
  cmd_tradeoff.cpp
  cmd_tune.cpp
  cmd_validate.cpp
  main.cpp
  output_dir.cpp)
target_compile_definitions(rgeso-tune PRIVATE RGESO_VERSION="${PROJECT_VERSION}")
target_link_libraries(rgeso-tune PRIVATE rgeso_io CLI11::CLI11 Threads::Threads rgeso_warnings rgeso_codegen)
rgeso_executable_sanitizer_defaults(rgeso-tune)
install(TARGETS rgeso-tune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

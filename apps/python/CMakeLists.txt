# The Python module `rgeso` (docs/python.md): one function per subcommand, on the
# library's runs (io/commands.h) as the CLI. Built when the top-level CMakeLists finds
# Python 3 and pybind11 (RGESO_PYTHON).
pybind11_add_module(rgeso_python module.cpp json_to_python.cpp json_to_python.h)
set_target_properties(rgeso_python PROPERTIES OUTPUT_NAME rgeso)
target_link_libraries(rgeso_python PRIVATE rgeso_io rgeso_warnings rgeso_codegen)

# Installed where that Python finds modules for the prefix (RGESO_PYTHON_INSTALL_DIR,
# cmake/RgesoPython.cmake).
install(TARGETS rgeso_python LIBRARY DESTINATION ${RGESO_PYTHON_INSTALL_DIR})

# The tests of the Python module (docs/python.md, Tests), added by tests/CMakeLists.txt
# when the module is built (RGESO_PYTHON).
# The module against the CLI on the shipped configs (test_module.py); PYTHONPATH
# is the built module's directory, RGESO_TUNE the built CLI.
add_test(NAME python.module
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.module PROPERTIES LABELS python TIMEOUT 300
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=$<TARGET_FILE_DIR:rgeso_python>;RGESO_TUNE=$<TARGET_FILE:rgeso-tune>;RGESO_CONFIGS=${PROJECT_SOURCE_DIR}/configs")
# cmake --install into a fresh prefix, then import the module from there.
add_test(NAME python.install
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DPYTHON=${Python3_EXECUTABLE}
                 -DMODULE_DIR=${RGESO_PYTHON_INSTALL_DIR}
                 -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_installed.py
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_import.cmake)
set_tests_properties(python.install PROPERTIES LABELS "python;install" TIMEOUT 300 RESOURCE_LOCK install_tree)

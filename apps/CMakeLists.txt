add_subdirectory(rgeso-tune)
if(RGESO_PYTHON)
  add_subdirectory(python)
endif()

# The discrete-time controller (docs/implementation.md): discretisation of the whole
# controller, the sampled-data loop and its analysis, the generated C code.
rgeso_add_area(implementation
  SOURCES
    controller.cpp
    sampled_data.cpp
  HEADERS
    controller.h
    options.h
    sampled_data.h
  PUBLIC_LIBS
    rgeso_observer)

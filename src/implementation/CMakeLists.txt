# The discrete-time controller (docs/implementation.md): discretisation of the whole
# controller, the sampled-data loop and its analysis, the generated C code.
rgeso_add_area(implementation
  SOURCES
    anf_export.cpp
    codegen.cpp
    controller.cpp
    export.cpp
    sampled_data.cpp
  HEADERS
    anf_export.h
    codegen.h
    controller.h
    export.h
    options.h
    sampled_data.h
  PUBLIC_LIBS
    rgeso_observer
    rgeso_estimation)

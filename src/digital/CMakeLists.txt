# Tuning on the sampled-data loop (docs/digital.md): problem (52) and the margin goals on
# the loop the processor runs, and the lowest sampling frequency with such a design.
# Above tuning and implementation, below workflow and io.
rgeso_add_area(digital
  SOURCES
    sampled_problem.cpp
    sampled_tune.cpp
  HEADERS
    sampled_problem.h
    sampled_tune.h
  PUBLIC_LIBS
    rgeso_implementation
    rgeso_tuning)

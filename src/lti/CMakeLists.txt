# Frequency grids, adaptive sampling, margins, peaks, state space.
rgeso_add_area(lti
  SOURCES
    discrete.cpp
    frequency_response.cpp
    log_grid.cpp
    state_space.cpp
  HEADERS
    discrete.h
    frequency_response.h
    log_grid.h
    state_space.h
  PUBLIC_LIBS
    rgeso_algebra)

# Adaptive notch filters and their Monte Carlo; depends on nothing above algebra.
rgeso_add_area(estimation
  SOURCES
    anf.cpp
    cascaded_anf.cpp
    direct_anf.cpp
    monte_carlo.cpp
    prefilter.cpp
  HEADERS
    anf.h
    cascaded_anf.h
    direct_anf.h
    monte_carlo.h
    prefilter.h
  PUBLIC_LIBS
    rgeso_algebra
    Threads::Threads)

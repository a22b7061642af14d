# Value sets, hulls, zero exclusion, refinement, Monte Carlo (depends on observer).
rgeso_add_area(robust
  SOURCES
    hull.cpp
    plant_robustness.cpp
    robust_check.cpp
    value_set.cpp
  HEADERS
    hull.h
    plant_robustness.h
    robust_check.h
    value_set.h
  PUBLIC_LIBS
    rgeso_observer
    Threads::Threads)

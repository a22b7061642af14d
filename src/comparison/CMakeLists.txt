# The method-neutral comparison of `compare --methods` (above tuning, bsf and dob).
rgeso_add_area(comparison
  SOURCES
    comparison.cpp
  HEADERS
    comparison.h
  PUBLIC_LIBS
    rgeso_tuning
    rgeso_bsf
    rgeso_dob)

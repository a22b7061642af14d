# `compare`: the GESO_1..4 of (62) against the RGESO (geso.h: bandwidths from (66),
# Table 6, Figs 7-8) and the method-neutral rows of `compare --methods` (comparison.h;
# above observer, bsf and dob).
rgeso_add_area(comparison
  SOURCES
    comparison.cpp
    geso.cpp
  HEADERS
    comparison.h
    geso.h
  PUBLIC_LIBS
    rgeso_observer
    rgeso_bsf
    rgeso_dob)

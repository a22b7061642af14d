# GESO/RGESO closed loop, its analysis (poles, margins, peaks) and the spec (52).
rgeso_add_area(observer
  SOURCES
    analysis.cpp
    loop.cpp
    spec.cpp
    warnings.cpp
  HEADERS
    analysis.h
    loop.h
    spec.h
    warnings.h
  PUBLIC_LIBS
    rgeso_lti)

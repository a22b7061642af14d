# Landau's band-stop-filter RST design and its Youla-Kucera form (depends on lti).
rgeso_add_area(bsf
  SOURCES
    analysis.cpp
    design.cpp
  HEADERS
    analysis.h
    design.h
  PUBLIC_LIBS
    rgeso_lti)

# Kim and Son's low-order harmonic disturbance observer (docs/dob.md): the design of
# (5)-(19), the robustness interval of (28), the observer-based controllers of the
# DC-motor study and the analysis and time response of the compensated loop.
rgeso_add_area(dob
  SOURCES
    controllers.cpp
    design.cpp
    loop_analysis.cpp
    plant.cpp
    robustness.cpp
    time_response.cpp
  HEADERS
    controllers.h
    design.h
    loop_analysis.h
    options.h
    plant.h
    robustness.h
    time_response.h
  PUBLIC_LIBS
    rgeso_lti)

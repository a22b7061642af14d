# The adaptive loop in simulation (docs/implementation.md, "The adaptive loop in
# simulation"): the discrete controller stepped sample by sample with its sections
# retuned by an ANF of src/estimation, the plant by ZOH or matrix-exponential sub-steps.
rgeso_add_area(simulation
  SOURCES
    bsf_loop.cpp
    campaign.cpp
    changes.cpp
    simulate.cpp
    stepper.cpp
  HEADERS
    bsf_loop.h
    campaign.h
    changes.h
    options.h
    simulate.h
    stepper.h
  PUBLIC_LIBS
    rgeso_implementation
    rgeso_estimation
    rgeso_bsf)

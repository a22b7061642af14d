# Problem (52), Ipopt adapter, NLopt global phase, verification. Only this area sees
# the Ipopt and NLopt headers (PRIVATE: the static library still carries them to the
# link of whatever uses it).
rgeso_add_area(tuning
  SOURCES
    continuation.cpp
    design_choice.cpp
    exchange.cpp
    global_phase.cpp
    local_solver.cpp
    options.cpp
    problem.cpp
    realisation.cpp
    robust_goal.cpp
    sqp_solver.cpp
    starts.cpp
    tradeoff.cpp
    tune.cpp
    # internal to the area (the steps of tune.cpp's run, NLopt's status names): built, not installed
    nlopt_status.h
    tune_steps.h
  HEADERS
    global_phase.h
    local_solver.h
    options.h
    problem.h
    realisation.h
    tradeoff.h
    tune.h
  PUBLIC_LIBS
    rgeso_observer
  PRIVATE_LIBS
    PkgConfig::IPOPT
    PkgConfig::NLOPT)

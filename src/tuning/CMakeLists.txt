# Problem (52), Ipopt adapter, NLopt global phase, verification. Only this area sees
# the Ipopt and NLopt headers (PRIVATE: the static library still carries them to the
# link of whatever uses it).
rgeso_add_area(tuning
  SOURCES
    compare.cpp
    global_phase.cpp
    local_solver.cpp
    options.cpp
    problem.cpp
    realisation.cpp
    tradeoff.cpp
    tune.cpp
  HEADERS
    compare.h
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

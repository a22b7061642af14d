# Polynomials, roots, balancing + eigenvalues, scalar solvers, errors (Eigen only).
rgeso_add_area(algebra
  SOURCES
    linalg.cpp
    polynomial.cpp
    scalar_solvers.cpp
  HEADERS
    enum_names.h
    errors.h
    fields.h
    linalg.h
    parallel.h
    polynomial.h
    scalar_solvers.h
  PUBLIC_LIBS
    Eigen3::Eigen)

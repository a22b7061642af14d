# Dependency direction (docs/architecture.md): arrows point down only.
#   io -> {tuning, robust} -> observer -> lti -> algebra;  estimation -> (Eigen only);
#   io -> dob -> lti
add_subdirectory(algebra)
add_subdirectory(lti)
add_subdirectory(dob)
add_subdirectory(observer)
add_subdirectory(robust)
add_subdirectory(tuning)
add_subdirectory(estimation)
add_subdirectory(io)

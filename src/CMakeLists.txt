# Dependency direction (docs/architecture.md): arrows point down only.
#   io -> workflow -> {tuning, robust} (the commands' runs, no JSON);
#   io -> comparison -> {observer, bsf, dob}; io -> table -> {tuning, robust};
#   io -> digital -> {tuning, implementation} (tuning on the sampled loop);
#   io -> implementation -> observer; tuning, robust -> observer -> lti -> algebra;
#   bsf -> lti;  io -> dob -> lti;  estimation -> (Eigen only)
add_subdirectory(algebra)
add_subdirectory(lti)
add_subdirectory(bsf)
add_subdirectory(dob)
add_subdirectory(observer)
add_subdirectory(robust)
add_subdirectory(tuning)
add_subdirectory(table)
add_subdirectory(implementation)
add_subdirectory(digital)
add_subdirectory(estimation)
add_subdirectory(simulation)
add_subdirectory(comparison)
add_subdirectory(workflow)
add_subdirectory(io)

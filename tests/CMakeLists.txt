include(GoogleTest)

# rgeso_add_test_program(AREA LIBS ... SOURCES ...): the test program <AREA>_tests of
# tests/<AREA>/ (tests mirror src/). Each links only its own area (and what that area
# stands on), so one area's work in progress does not stop another's tests from
# building. Every test gets the label <AREA>; the sanitizer run of .ci/run selects by
# label (docs/architecture.md, Tooling).
function(rgeso_add_test_program area)
  cmake_parse_arguments(PARSE_ARGV 1 A "" "" "LIBS;SOURCES")
  set(_t ${area}_tests)
  add_executable(${_t} ${A_SOURCES})
  target_include_directories(${_t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${_t} PRIVATE ${A_LIBS} GTest::gtest_main Threads::Threads rgeso_warnings rgeso_codegen)
  target_compile_definitions(${_t} PRIVATE
    RGESO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RGESO_CLI="$<TARGET_FILE:rgeso-tune>")
  rgeso_executable_sanitizer_defaults(${_t})
  gtest_discover_tests(${_t} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area} TIMEOUT 600)
endfunction()

# rgeso_long_tests(AREA TEST...): the tests of <AREA>_tests named here (Suite.Name) get the
# labels AREA and `long`. They run in every plain `ctest`; the sanitizer stage of .ci/run
# leaves them out (`-LE long`), because under the sanitizers each takes 20 s to 4 min
# (docs/architecture.md, Tooling: the list, the rule and the figures). The labels are set
# by a ctest include file read after the discovered tests'. ctest ignores a name that no
# longer exists (measured: a renamed test kept its old entry and ran unlabelled), so a
# rename must be carried here by hand.
function(rgeso_long_tests area)
  set(_script "")
  foreach(_name IN LISTS ARGN)
    string(APPEND _script "set_tests_properties([==[${_name}]==] PROPERTIES LABELS \"${area};long\")\n")
  endforeach()
  set(_file ${CMAKE_CURRENT_BINARY_DIR}/${area}_long_tests.cmake)
  file(WRITE ${_file} "${_script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_file})
endfunction()

rgeso_add_test_program(algebra
  LIBS
    rgeso_algebra
  SOURCES
    algebra/parallel_test.cpp
    algebra/polynomial_test.cpp)

# lti_tests also links observer: three tests of margins_test.cpp check the margin
# invariants on the VCM closed loop (ClosedLoop, analyse()).
rgeso_add_test_program(lti
  LIBS
    rgeso_observer
  SOURCES
    lti/discrete_test.cpp
    lti/disk_margin_test.cpp
    lti/log_grid_test.cpp
    lti/margins_test.cpp
    lti/repeated_roots_test.cpp)

rgeso_add_test_program(bsf
  LIBS
    rgeso_bsf
  SOURCES
    bsf/design_test.cpp)

rgeso_add_test_program(observer
  LIBS
    rgeso_observer
  SOURCES
    observer/independent_margins_test.cpp
    observer/loop_test.cpp
    observer/scale_test.cpp
    observer/vcm_tables_test.cpp
    observer/warnings_test.cpp)
rgeso_long_tests(observer
  IndependentMargins.SeededRandomLoops
  IndependentMargins.Q1Loops)

rgeso_add_test_program(robust
  LIBS
    rgeso_robust
  SOURCES
    robust/factor_bound_test.cpp
    robust/hull_test.cpp
    robust/scaling_test.cpp
    robust/value_set_plot_test.cpp
    robust/value_set_test.cpp
    robust/robust_budget_test.cpp
    robust/vcm_robust_test.cpp)
rgeso_long_tests(robust
  Jobs.ResultsDoNotDependOnTheThreadCount)

# tuning_tests also links comparison: GESO bandwidths from (66) (comparison/geso.h) are
# the independent oracle of the GESO tunes (geso_tune_test, tradeoff_test).
rgeso_add_test_program(tuning
  LIBS
    rgeso_tuning
    rgeso_comparison
  SOURCES
    tuning/constraint_kind_test.cpp
    tuning/geso_tune_test.cpp
    tuning/goals_test.cpp
    tuning/goal_binding_test.cpp
    tuning/global_phase_test.cpp
    tuning/realisation_test.cpp
    tuning/tradeoff_test.cpp
    tuning/tune_budget_test.cpp
    tuning/tune_test.cpp)
rgeso_long_tests(tuning
  Goals.InfeasibleGoalIsNamedInTheMessage
  TuneInfeasible.ReportsLeastViolatingDesignAndViolations
  TradeoffVcm.ContinuationMatchesColdSolvesAndRisesAsTheLimitTightens
  GlobalPhaseSet.TuneReachesOrBeatsDifferentialEvolution
  GoalSet.TuneWithAMarginGoalReachesOrBeatsTheReferences
  TuneVcm.SameConfigSameDesign
  TradeoffGeso.AnalyticCurveAndInfeasibleLimits
  TuneStart.UnstableStartStillTunes)

rgeso_add_test_program(implementation
  LIBS
    rgeso_implementation
  SOURCES
    implementation/anf_export_test.cpp
    implementation/controller_test.cpp
    implementation/sampled_data_test.cpp)

rgeso_add_test_program(simulation
  LIBS
    rgeso_simulation
  SOURCES
    simulation/bsf_loop_test.cpp
    simulation/campaign_test.cpp
    simulation/changes_test.cpp
    simulation/simulation_test.cpp)

rgeso_add_test_program(estimation
  LIBS
    rgeso_estimation
  SOURCES
    estimation/convergence_test.cpp
    estimation/direct_anf_test.cpp
    estimation/monte_carlo_test.cpp
    estimation/requirement_test.cpp
    estimation/tracking_test.cpp)

rgeso_add_test_program(dob
  LIBS
    rgeso_dob
  SOURCES
    dob/dc_motor_test.cpp
    dob/design_test.cpp
    dob/loop_analysis_test.cpp
    dob/robustness_test.cpp)
rgeso_add_test_program(comparison
  LIBS
    rgeso_comparison
  SOURCES
    comparison/dob_row_test.cpp
    comparison/geso_test.cpp)
# table_tests also links io: the table's axes are resolved on the config's JSON there
# (io/table_config.*), next to the grid of src/table.
rgeso_add_test_program(table
  LIBS
    rgeso_io
  SOURCES
    table/cell_test.cpp
    table/grid_test.cpp
    table/table_config_test.cpp)

rgeso_add_test_program(digital
  LIBS
    rgeso_digital
  SOURCES
    digital/sampled_problem_test.cpp
    digital/sampled_tune_test.cpp)
rgeso_long_tests(digital
  SampledTune.RateSearchBracketsTheLowestPassingRate
  SampledTune.TooLowARateIsInfeasibleWithTheBindingRequirementNamed
  SampledTune.TradeoffPointsMeetTheirLimitsOnTheSampledLoop
  SampledTune.VcmAt50kHzMeetsTheSpecOnAnIndependentSampledModel
  SampledTune.VcmAt20kHzMeetsTheSpecWithTheControllerGainsTuned
  SampledTune.FractionalDelayDesignMeetsTheSpecOnAnIndependentModel
  SampledTune.CallersStopEndsTheSampledSolve)

rgeso_add_test_program(workflow
  LIBS
    rgeso_workflow
  SOURCES
    workflow/export_run_test.cpp
    workflow/robust_run_test.cpp)
rgeso_add_test_program(io
  LIBS
    rgeso_io
  SOURCES
    io/config_test.cpp
    io/dob_forms_test.cpp
    io/mutation_test.cpp
    io/report_results_test.cpp
    io/report_test.cpp
    io/result_report_test.cpp
    io/round_trip_test.cpp
    io/svg_test.cpp
    io/tuning_results_test.cpp)
# report_test compares the report header with the project version.
target_compile_definitions(io_tests PRIVATE RGESO_VERSION_STRING="${PROJECT_VERSION}")

rgeso_add_test_program(cli
  LIBS
    rgeso_io
  SOURCES
    cli/all_configs_test.cpp
    cli/anf_cli_test.cpp
    cli/bsf_cli_test.cpp
    cli/compare_dob_cli_test.cpp
    cli/config_cli_test.cpp
    cli/dob_cli_test.cpp
    cli/export_cli_test.cpp
    cli/tune_sampled_cli_test.cpp
    cli/hostile_input_cli_test.cpp
    cli/margins_cli_test.cpp
    cli/output_dir_cli_test.cpp
    cli/reliability_cli_test.cpp
    cli/robust_cli_test.cpp
    cli/simulate_cli_test.cpp
    cli/summary_cli_test.cpp
    cli/goals_cli_test.cpp
    cli/table_cli_test.cpp
    cli/tradeoff_cli_test.cpp
    cli/tune_cli_test.cpp)
add_dependencies(cli_tests rgeso-tune)
rgeso_long_tests(cli
  AllConfigs.EachShippedConfigRunsAndReports
  TuneSampledCli.FiftyKilohertzMeetsTheSpecAndExportAgrees
  TuneSampledCli.TwentyKilohertzMeetsTheSpecWithTheControllerGainsTuned
  TuneSampledCli.BadRateAndRobustGoalAreExit2
  SummaryCli.InfeasibleStatusIsPrintedOnce
  TuneCli.InfeasibleSpecExitsOneAndNamesTheConstraint
  ExportCli.FractionalDelayAndCompensationKeys
  TableCli.MidpointValidationCatchesACoarseTable)
# output_dir_cli_test compares the manifest's tool version with the project version.
target_compile_definitions(cli_tests PRIVATE RGESO_VERSION_STRING="${PROJECT_VERSION}")

# The installed package: install into a temporary prefix, then configure, build and run
# the consumer project tests/consumer/ against it.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DCXX=${CMAKE_CXX_COMPILER}
                 -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/install_and_build.cmake)
# RESOURCE_LOCK: one `cmake --install` of the build tree at a time (python.install is the other).
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 600 RESOURCE_LOCK install_tree)

# The Python module's tests (apps/python/tests: pytest against the CLI, the install).
if(RGESO_PYTHON)
  add_subdirectory(${PROJECT_SOURCE_DIR}/apps/python/tests ${CMAKE_CURRENT_BINARY_DIR}/python)
endif()

# The fuzz target's function with its corpus replay (ctest fuzz.replay, every build) and,
# with RGESO_FUZZ (clang only), the libFuzzer target (tests/fuzz/CMakeLists.txt).
option(RGESO_FUZZ "Build the libFuzzer target tests/fuzz/config_fuzzer (clang)" OFF)
add_subdirectory(fuzz)

if(RGESO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # rgeso_add_benchmark(NAME LIB): tests/bench/NAME.cpp (not run by ctest).
  function(rgeso_add_benchmark name lib)
    add_executable(${name} bench/${name}.cpp)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE RGESO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(${name} PRIVATE ${lib} benchmark::benchmark Threads::Threads rgeso_warnings rgeso_codegen)
    rgeso_executable_sanitizer_defaults(${name})
  endfunction()
  rgeso_add_benchmark(bench_anf rgeso_io)
  rgeso_add_benchmark(bench_bsf rgeso_bsf)
  rgeso_add_benchmark(bench_export rgeso_implementation)
  rgeso_add_benchmark(bench_margins rgeso_observer)
  rgeso_add_benchmark(bench_robust rgeso_io)
  rgeso_add_benchmark(bench_table rgeso_io)
  rgeso_add_benchmark(bench_tune rgeso_io)
  rgeso_add_benchmark(count_margins rgeso_io)
endif()

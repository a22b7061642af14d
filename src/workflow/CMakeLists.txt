# The library's workflows (docs/architecture.md): what a command does beyond parsing and
# writing, as functions on typed options and results, no JSON and no files, so the CLI,
# the installed library and other front ends run the same steps. Above the method areas,
# below io.
rgeso_add_area(workflow
  SOURCES
    compare_run.cpp
    export_run.cpp
    robust_goal.cpp
    robust_run.cpp
    tune_run.cpp
  HEADERS
    compare_run.h
    export_run.h
    robust_goal.h
    robust_run.h
    tradeoff_options.h
    tune_run.h
  PUBLIC_LIBS
    rgeso_comparison
    rgeso_digital
    rgeso_implementation
    rgeso_robust
    rgeso_tuning)

# Config parsing and report serialisation (to and from strings; files are the app's).
# Only this area sees nlohmann-json (its headers expose the json type, hence PUBLIC).
rgeso_add_area(io
  SOURCES
    anf_config.cpp
    anf_report.cpp
    config.cpp
    fields_json.cpp
    format.cpp
    json_reader.cpp
    plots.cpp
    report.cpp
    robust_config.cpp
    robust_report.cpp
    svg.cpp
    tuning_config.cpp
    tuning_report.cpp
  HEADERS
    anf_config.h
    anf_report.h
    config.h
    fields_json.h
    format.h
    json_reader.h
    plots.h
    report.h
    robust_config.h
    robust_report.h
    svg.h
    tuning_config.h
    tuning_report.h
  PUBLIC_LIBS
    rgeso_observer
    rgeso_robust
    rgeso_tuning
    rgeso_estimation
    nlohmann_json::nlohmann_json)
target_compile_definitions(rgeso_io PRIVATE RGESO_VERSION_STRING="${PROJECT_VERSION}")

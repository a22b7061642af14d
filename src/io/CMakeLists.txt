# Config parsing and report serialisation (to and from strings; files are the app's).
# Only this area sees nlohmann-json (its headers expose the json type, hence PUBLIC).
rgeso_add_area(io
  SOURCES
    anf_io.cpp
    config.cpp
    json_reader.cpp
    report.cpp
    robust_io.cpp
    svg.cpp
    tuning_io.cpp
  HEADERS
    anf_io.h
    config.h
    json_reader.h
    report.h
    robust_io.h
    svg.h
    tuning_io.h
  PUBLIC_LIBS
    rgeso_observer
    rgeso_robust
    rgeso_tuning
    rgeso_estimation
    nlohmann_json::nlohmann_json)
target_compile_definitions(rgeso_io PRIVATE RGESO_VERSION_STRING="${PROJECT_VERSION}")

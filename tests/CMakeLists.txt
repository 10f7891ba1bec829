# tests/ mirrors src/: tests/<module>/ holds the evidence for that module's requirements (spec/requirements.yaml).
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_package(rapidcheck REQUIRED)
find_program(STEEPWALK_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT STEEPWALK_PYTHON3)
  find_program(STEEPWALK_PYTHON3 NAMES python3 REQUIRED)
endif()

add_subdirectory(support)
add_subdirectory(qp)
add_subdirectory(cli)
add_subdirectory(model)
add_subdirectory(spec)
add_subdirectory(install)

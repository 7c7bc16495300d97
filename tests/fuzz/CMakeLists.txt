# libFuzzer harnesses (clang, -DHELIX_SANITIZE=address,undefined -DHELIX_FUZZ=ON, the sanitizer
# pass's tree: deploy/test.sh --fuzz): every
# file and sample helix reads from outside, each into the code that reads it, under ASan and
# UBSan. `ctest -L fuzz` runs each for HELIX_FUZZ_SECONDS from the seeds (the repository's files,
# and library files and CDR samples made by helix_fuzz_seeds); corpora grow in the build tree between runs.
set(HELIX_FUZZ_SECONDS 20 CACHE STRING "Seconds each harness runs under ctest -L fuzz")

add_library(helix_fuzz_input STATIC fuzz_input.cpp)
target_include_directories(helix_fuzz_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(helix_fuzz_input PUBLIC HELIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(helix_fuzz_input PRIVATE helix_warnings)

add_executable(helix_fuzz_seeds make_seeds.cpp)
target_link_libraries(helix_fuzz_seeds PRIVATE helix_fuzz_input helix_plan_convert helix_convert
  helix_idl helix_dds helix_recording helix_warnings)
set(HELIX_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_test(NAME fuzz.seeds COMMAND helix_fuzz_seeds ${HELIX_FUZZ_SEEDS})
set_tests_properties(fuzz.seeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_seeds)

add_custom_target(helix_fuzzers)
add_dependencies(helix_fuzzers helix_fuzz_seeds)

# helix_fuzzer(NAME MAX_LEN BYTES LIBS ... SEEDS ...): helix_fuzz_NAME from NAME_fuzz.cpp and the
# test fuzz.NAME; SEEDS are files or folders; MADE adds helix_fuzz_seeds' folder NAME, and
# regressions/NAME (every input that once crashed a harness, run first) is always added.
function(helix_fuzzer name)
  cmake_parse_arguments(F "MADE" "MAX_LEN" "LIBS;SEEDS" ${ARGN})
  add_executable(helix_fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(helix_fuzz_${name} PRIVATE helix_fuzz_input ${F_LIBS} helix_warnings)
  target_link_options(helix_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(helix_fuzzers helix_fuzz_${name})
  set(seeds ${F_SEEDS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND seeds ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  if(F_MADE)
    list(APPEND seeds ${HELIX_FUZZ_SEEDS}/${name})
  endif()
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:helix_fuzz_${name}>
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name} ${HELIX_FUZZ_SECONDS} ${F_MAX_LEN}
                   ${seeds})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
  if(F_MADE)
    set_tests_properties(fuzz.${name} PROPERTIES FIXTURES_REQUIRED fuzz_seeds)
  endif()
endfunction()

set(src ${PROJECT_SOURCE_DIR})
helix_fuzzer(library_file MADE MAX_LEN 65536 LIBS helix_library)
helix_fuzzer(vehicle_file MAX_LEN 65536 LIBS helix_vehicle
  SEEDS ${src}/libcore/vehicle/data/lynx.yaml ${src}/libcore/vehicle/data/uh60a.yaml)
helix_fuzzer(library_definition MAX_LEN 16384 LIBS helix_builder
  SEEDS ${src}/deploy/library/lynx-paper.yaml ${src}/tests/integration/data/reference-subset.yaml
        ${src}/tests/integration/data/trims-only.yaml)
helix_fuzzer(mission_file MAX_LEN 8192 LIBS helix_smoother SEEDS ${src}/deploy/missions)
helix_fuzzer(sim_config MAX_LEN 8192 LIBS helix_sim SEEDS ${src}/deploy/sim)
helix_fuzzer(estimator_config MAX_LEN 8192 LIBS helix_estimator SEEDS ${src}/deploy/estimator)
helix_fuzzer(system_file MAX_LEN 8192 LIBS helix_launch
  SEEDS ${src}/deploy/experiment/system.yaml ${src}/tests/integration/data/launch-plan.yaml)
helix_fuzzer(path_request MADE MAX_LEN 8192 LIBS helix_plan_convert helix_smoother helix_dds)
helix_fuzzer(primitive_request MADE MAX_LEN 1024
  LIBS helix_request_check helix_smoother helix_dds)
helix_fuzzer(motion_library MADE MAX_LEN 65536 LIBS helix_convert helix_smoother helix_dds)
helix_fuzzer(sensor_samples MADE MAX_LEN 32768 LIBS helix_estimate_convert helix_dds)
helix_fuzzer(recording_file MADE MAX_LEN 65536 LIBS helix_recording)

# libFuzzer targets (docs/fuzzing.md), built with -DRACEWAY_FUZZ=ON by clang in a build directory
# of their own (scripts/fuzz.sh): the library is instrumented (fuzzer-no-link, ASan, UBSan) by the
# top-level CMakeLists; each target links libFuzzer's main.
function(raceway_fuzz_target name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE raceway)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz
                                           UNITY_BUILD OFF)
endfunction()

# Relative paths in a fuzzed case or sweep (excitation records, base cases) resolve against
# examples/, so the seeds' own references are found.
raceway_fuzz_target(fuzz_case fuzz_case.cpp
                    RACEWAY_FUZZ_CASE_PATH="${PROJECT_SOURCE_DIR}/examples/fuzz_case.toml")
raceway_fuzz_target(fuzz_sweep fuzz_sweep.cpp
                    RACEWAY_FUZZ_SWEEP_PATH="${PROJECT_SOURCE_DIR}/examples/fuzz_sweep.toml")
raceway_fuzz_target(fuzz_signal_csv fuzz_signal.cpp RACEWAY_FUZZ_EXTENSION=".csv")
raceway_fuzz_target(fuzz_signal_mat fuzz_signal.cpp RACEWAY_FUZZ_EXTENSION=".mat")
raceway_fuzz_target(fuzz_signal_h5 fuzz_signal.cpp RACEWAY_FUZZ_EXTENSION=".h5")
raceway_fuzz_target(fuzz_units fuzz_units.cpp)

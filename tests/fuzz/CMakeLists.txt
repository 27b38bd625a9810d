# libFuzzer targets for every parser (scripts/fuzz.sh builds them with the fuzz preset and runs
# each on its corpus in tests/fuzz/corpus/<target>/). Clang only.
set(DC_FUZZ_TARGETS
  fuzz_ros_map_yaml
  fuzz_image
  fuzz_text_map
  fuzz_scenario
  fuzz_sweep
  fuzz_csv
  fuzz_run_outputs
  fuzz_scenario_key
)
foreach(target IN LISTS DC_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE discoverage::io discoverage_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_all DEPENDS ${DC_FUZZ_TARGETS})

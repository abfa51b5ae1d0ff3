# libFuzzer targets (clang only): one per reader this project writes itself, one for the planner.
# Built in the sanitizer tree of scripts/sanitize.sh; run by scripts/fuzz.sh (and .ci/run).
function(spacecurve_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE spacecurve::spacecurve)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  spacecurve_warnings(${name})
endfunction()

spacecurve_fuzzer(fuzz_text_reader)
spacecurve_fuzzer(fuzz_pcd_reader)
spacecurve_fuzzer(fuzz_ply_reader)
spacecurve_fuzzer(fuzz_planner)

# libFuzzer targets (the `fuzz` preset; scripts/fuzz-smoke.sh runs them). Our libraries carry
# the coverage and sanitizers (top-level CMakeLists.txt); only these executables get libFuzzer's main.
function(cgstep_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE cgstep_app)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support) # finite.hpp
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
cgstep_fuzzer(scene_fuzzer)
cgstep_fuzzer(lesson_fuzzer)
cgstep_fuzzer(cli_fuzzer)

# The seed corpora, written at build time from the built-in lessons and scenes (fuzz/seeds holds
# the hand-made ones).
add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE cgstep_app)
set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_custom_command(OUTPUT ${corpus}/written
  COMMAND fuzz_seeds ${corpus}
  COMMAND ${CMAKE_COMMAND} -E touch ${corpus}/written
  DEPENDS fuzz_seeds
  COMMENT "Writing the fuzz targets' seed corpora")
add_custom_target(fuzzers ALL DEPENDS scene_fuzzer lesson_fuzzer cli_fuzzer ${corpus}/written)

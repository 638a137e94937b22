# Google Benchmark programs: run by hand (build/bench/clip_bench), never as tests.
find_package(benchmark REQUIRED)
add_executable(clip_bench clip_bench.cpp)
target_link_libraries(clip_bench PRIVATE cgstep_engine benchmark::benchmark)
add_executable(hidden_bench hidden_bench.cpp)
target_link_libraries(hidden_bench PRIVATE cgstep_engine benchmark::benchmark)
# The recorder switched off: lesson programs' silent runs and the clipper's silent path against
# their algorithms called directly and a plain Cohen–Sutherland.
add_executable(recorder_bench recorder_bench.cpp)
target_link_libraries(recorder_bench PRIVATE cgstep_engine cgstep_lab benchmark::benchmark)

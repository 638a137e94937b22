# Google Benchmark programs: run by hand (build/bench/clip_bench), never as tests.
find_package(benchmark REQUIRED)
add_executable(clip_bench clip_bench.cpp)
target_link_libraries(clip_bench PRIVATE cgstep_engine benchmark::benchmark)
add_executable(hidden_bench hidden_bench.cpp)
target_link_libraries(hidden_bench PRIVATE cgstep_engine benchmark::benchmark)
# The issue's raster figure. With Mesa's OSMesa (libosmesa6-dev, optional: not in packages.txt)
# the same binary also times llvmpipe drawing the same sphere, for a ratio from one run.
add_executable(raster_bench raster_bench.cpp)
target_link_libraries(raster_bench PRIVATE cgstep_engine benchmark::benchmark)

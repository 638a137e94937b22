cmake_minimum_required(VERSION 3.25)
project(cgstep VERSION 0.1.0 DESCRIPTION "The computer-graphics pipeline, step by step" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(CGSTEP_BUILD_TESTS "Build the tests and benchmarks" ON)
option(CGSTEP_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only; the fuzz preset)" OFF)
if(CGSTEP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CGSTEP_BUILD_FUZZERS needs clang for libFuzzer (cmake --preset fuzz)")
  endif()
  # Coverage for libFuzzer and the sanitizers on all of our code; fuzz/ links libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The engine first: it must build and link with no Qt at all.
add_subdirectory(engine)
# The Lab's measurements beside it, Qt-free too.
add_subdirectory(lab)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Svg LinguistTools)
# After Qt: the Qt 6 build of QCustomPlot (QCustomPlot without the suffix is the Qt 5 one).
find_package(QCustomPlotQt6 REQUIRED)
find_package(GIF 5 REQUIRED) # animated export (libgif-dev)
qt_standard_project_setup()
add_subdirectory(app)

if(CGSTEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
if(CGSTEP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

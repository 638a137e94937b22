# cgstep_engine: the algorithms, their records and the lesson programs. No Qt.
add_library(cgstep_engine STATIC
  angles.cpp
  clip.cpp
  matrix.hpp
  nest_square.cpp
  program.cpp
  record.cpp
  spherical.cpp
  text.cpp
  transform2d.cpp
  transform3d.cpp
  viewing.cpp
  viewport.cpp
  wireframe.cpp
  lessons/l01_transforms2d.cpp
  lessons/l02_clipping.cpp
  lessons/l03_screen.cpp
  lessons/l04_transforms3d.cpp
  lessons/l05_axes.cpp
  lessons/l06_viewing.cpp
  lessons/l07_depth.cpp
  lessons/space_records.cpp
  lessons/registry.cpp
)
target_include_directories(cgstep_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(cgstep_engine PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion)

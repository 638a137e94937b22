# cgstep_engine: the algorithms, their records and the lesson programs. No Qt.
# Folders by role: core (geometry, matrices, records, programs), transforms, algorithms,
# models, lessons; includes are rooted here ("core/record.hpp").
add_library(cgstep_engine STATIC
  core/angles.cpp
  algorithms/backface.cpp
  algorithms/clip.cpp
  algorithms/image_space.cpp
  algorithms/outline_spans.cpp
  algorithms/masking.cpp
  algorithms/containment.cpp
  algorithms/edge_intersection.cpp
  algorithms/minimax.cpp
  algorithms/hidden_lines.cpp
  algorithms/near_cut.cpp
  algorithms/pair_chain.cpp
  algorithms/plane_depth.cpp
  algorithms/raycast.cpp
  algorithms/shading.cpp
  algorithms/sphere_image.cpp
  algorithms/sphere_shading.cpp
  algorithms/sphere_level.cpp
  algorithms/sphere_mapping.cpp
  algorithms/sphere_experiment.cpp
  algorithms/subtractive.cpp
  algorithms/find_angle.cpp
  core/matrix.hpp
  algorithms/nest_square.cpp
  core/program.cpp
  core/record.cpp
  core/face.cpp
  core/scene.cpp
  transforms/spherical.cpp
  core/text.cpp
  transforms/transform2d.cpp
  transforms/transform3d.cpp
  transforms/viewing.cpp
  transforms/viewport.cpp
  models/face_scenes.cpp
  models/masking_scenes.cpp
  models/picture.cpp
  models/uv_sphere.cpp
  models/sphere_facets.cpp
  models/digiimage_card.cpp
  models/wireframe.cpp
  lessons/l01_transforms2d.cpp
  lessons/l02_clipping.cpp
  lessons/l03_screen.cpp
  lessons/l04_transforms3d.cpp
  lessons/l05_axes.cpp
  lessons/l06_viewing.cpp
  lessons/l07_depth.cpp
  lessons/l08_backfaces.cpp
  lessons/l09_hidden_lines.cpp
  lessons/face_records.cpp
  lessons/l10_image_space.cpp
  lessons/l11_light.cpp
  lessons/l12_sphere.cpp
  lessons/l12_survey.cpp
  lessons/light_setup.cpp
  lessons/face_view.cpp
  lessons/space_records.cpp
  lessons/registry.cpp
)
target_include_directories(cgstep_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(cgstep_engine PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion)

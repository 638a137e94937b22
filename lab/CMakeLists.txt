# cgstep_lab: the Lab's measurements (issue 11), Qt-free as the engine whose algorithms it runs
# with the recorder off. One file per stage; includes are rooted at the repository ("lab/row.hpp").
add_library(cgstep_lab STATIC
  distances.cpp
  edge_reference.cpp
  exact_reference.cpp
  image_metrics.cpp
  lab_sphere.cpp
  mesh_search.cpp
  random_scene.cpp
  stage.cpp
  stage_containment.cpp
  stage_depth.cpp
  stage_hidden.cpp
  stage_intersection.cpp
  stage_raster.cpp
  stage_shading.cpp
  stage_sphere.cpp
  stages.cpp
  tessellations.cpp
  timing.cpp
)
target_include_directories(cgstep_lab PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgstep_lab PUBLIC cgstep_engine)
target_compile_options(cgstep_lab PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion)

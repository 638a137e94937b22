# cgstep_lab: the Lab's measurements (issue 11), Qt-free as the engine whose algorithms it runs
# with the recorder off. One file per stage; includes are rooted at the repository ("lab/row.hpp").
add_library(cgstep_lab STATIC
  exact_reference.cpp
  image_metrics.cpp
  stage.cpp
  timing.cpp
)
target_include_directories(cgstep_lab PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgstep_lab PUBLIC cgstep_engine)
target_compile_options(cgstep_lab PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion)

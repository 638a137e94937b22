# One test binary per area; every GoogleTest case is its own CTest entry.
find_package(GTest REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Test)
include(GoogleTest)

# The engine's tests link no Qt, as the engine itself.
add_executable(engine_tests
  angles_test.cpp
  backface_test.cpp
  clip_robust_test.cpp
  clip_test.cpp
  containment_test.cpp
  face_scenes_test.cpp
  face_test.cpp
  find_angle_test.cpp
  sphere_experiment_test.cpp
  hidden_lines_test.cpp
  image_space_lesson_test.cpp
  image_space_test.cpp
  outline_spans_test.cpp
  lesson_programs_test.cpp
  light_lesson_test.cpp
  masking_test.cpp
  near_cut_test.cpp
  nest_square_test.cpp
  number_text_test.cpp
  pair_chain_test.cpp
  pair_tests_test.cpp
  plane_depth_test.cpp
  program_test.cpp
  raycast_test.cpp
  shading_test.cpp
  sphere_image_test.cpp
  sphere_shading_test.cpp
  sphere_facets_test.cpp
  subtractive_test.cpp
  transform2d_test.cpp
  transform3d_test.cpp
  viewing_test.cpp
  viewport_test.cpp
)
target_link_libraries(engine_tests PRIVATE cgstep_engine GTest::gtest_main)
target_include_directories(engine_tests PRIVATE support)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 30)

# Everything from the Qt side: a main that starts a QApplication on the offscreen platform.
# cgstep_qt_tests(name sources... [TIMEOUT seconds]): TIMEOUT bounds each case in CTest.
function(cgstep_qt_tests name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "")
  set(extra)
  if(arg_TIMEOUT)
    set(extra TIMEOUT ${arg_TIMEOUT})
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS} qt_test_main.cpp)
  target_link_libraries(${name} PRIVATE cgstep_app GTest::gtest Qt6::Test)
  target_include_directories(${name} PRIVATE support)
  target_compile_definitions(${name} PRIVATE
    CGSTEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CGSTEP_BINARY="$<TARGET_FILE:cgstep>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" ${extra})
endfunction()

cgstep_qt_tests(lessons_tests lesson_catalog_test.cpp lesson_text_test.cpp scene_file_test.cpp)
cgstep_qt_tests(trace_tests trace_json_test.cpp golden_test.cpp)
cgstep_qt_tests(app_tests main_window_test.cpp interaction_test.cpp lab_window_test.cpp)
target_link_libraries(app_tests PRIVATE QCustomPlotQt6::QCustomPlotQt6)
cgstep_qt_tests(layout_tests layout_test.cpp)
# Self-study: exercises checked against the records, practice's states, draws and counts.
cgstep_qt_tests(practice_tests practice/exercise_test.cpp practice/practice_test.cpp practice/practice_window_test.cpp)
cgstep_qt_tests(views_tests views_test.cpp)
cgstep_qt_tests(cli_tests cli_test.cpp export_test.cpp frame_test.cpp animation_test.cpp handout_test.cpp)
add_dependencies(cli_tests cgstep)
# The window driven by seeded random actions; a hang is ended by the test's watchdog, else here.
cgstep_qt_tests(soak_tests soak/soak_test.cpp soak/soak_fixture.cpp soak/soak_actions.cpp
  soak/soak_scene_actions.cpp soak/soak_checks.cpp TIMEOUT 300)
# The Lab: its Qt-free measurements (lab/) and the bench and mesh commands that print them.
cgstep_qt_tests(lab_tests lab/timing_test.cpp lab/metrics_test.cpp lab/mesh_search_test.cpp lab/stages_test.cpp
  lab/lab_cli_test.cpp lab/ui_rows_test.cpp TIMEOUT 300)
target_link_libraries(lab_tests PRIVATE cgstep_lab)
add_dependencies(lab_tests cgstep)

# cgstep_app: the Qt side (lesson files, views, command line), as a library so that the
# tests drive the same code as the `cgstep` binary.
add_library(cgstep_app STATIC
  chart_view.cpp
  cli.cpp
  export.cpp
  json_locate.cpp
  language.cpp
  lesson_catalog.cpp
  lesson_session.cpp
  lesson_text.cpp
  main_window.cpp
  matrix_panel.cpp
  number_format.cpp
  drawing_style.cpp
  param_panel.cpp
  plane_view.cpp
  scene_file.cpp
  space_view.cpp
  step_bar.cpp
  text_panel.cpp
  trace_json.cpp
  trace_text.cpp
)
target_include_directories(cgstep_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgstep_app PUBLIC cgstep_engine Qt6::Widgets Qt6::PrintSupport Qt6::Svg
  PRIVATE QCustomPlotQt6::QCustomPlotQt6)
target_compile_definitions(cgstep_app PRIVATE CGSTEP_VERSION="${PROJECT_VERSION}")
target_compile_options(cgstep_app PRIVATE -Wall -Wextra)

# The lesson folders, compiled in at :/lessons/…; --lessons DIR reads a folder instead.
file(GLOB_RECURSE lesson_files CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/lessons
     ${PROJECT_SOURCE_DIR}/lessons/*/lesson.json ${PROJECT_SOURCE_DIR}/lessons/*/*.md)
set(lesson_paths)
foreach(f IN LISTS lesson_files)
  list(APPEND lesson_paths ${PROJECT_SOURCE_DIR}/lessons/${f})
endforeach()
qt_add_resources(cgstep_app lessons
  PREFIX /lessons
  BASE ${PROJECT_SOURCE_DIR}/lessons
  FILES ${lesson_paths}
)

# UI strings through Qt Linguist; the .qm files land at :/i18n/.
qt_add_translations(cgstep_app
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/cgstep_th.ts ${PROJECT_SOURCE_DIR}/translations/cgstep_en.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none
)

qt_add_executable(cgstep main.cpp)
target_link_libraries(cgstep PRIVATE cgstep_app)

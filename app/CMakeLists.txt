# cgstep_app: the Qt side, as a library so that the tests drive the same code as the `cgstep`
# binary. Folders by role: session (lesson files, the walk, languages), views, panels, window,
# cli; includes are rooted here ("views/plane_view.hpp").
add_library(cgstep_app STATIC
  cli/cli.cpp
  cli/cli_checks.cpp
  cli/frame.cpp
  cli/lab_commands.cpp
  cli/lab_rows.cpp
  cli/ui_bench.cpp
  cli/trace_json.cpp
  cli/trace_text.cpp
  views/chart_labels.cpp
  views/lab_charts.cpp
  session/lab_names.cpp
  window/lab_window.cpp
  panels/exercise_box.cpp
  panels/matrix_grid.cpp
  panels/matrix_panel.cpp
  panels/rich_label.cpp
  panels/param_panel.cpp
  panels/param_player.cpp
  panels/step_bar.cpp
  panels/text_panel.cpp
  panels/typeset.cpp
  session/exercise.cpp
  session/json_locate.cpp
  session/language.cpp
  session/lesson_catalog.cpp
  session/lesson_session.cpp
  session/lesson_text.cpp
  session/number_format.cpp
  session/practice.cpp
  session/scene_file.cpp
  session/thai_dictionary.cpp
  views/chart_view.cpp
  views/drawing_style.cpp
  views/label_layout.cpp
  views/plane_view.cpp
  views/record_painter.cpp
  views/space_view.cpp
  views/step_view.cpp
  window/animation.cpp
  window/export.cpp
  window/gif_writer.cpp
  window/handout.cpp
  window/main_window.cpp
)
target_include_directories(cgstep_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgstep_app PUBLIC cgstep_engine cgstep_lab Qt6::Widgets Qt6::PrintSupport Qt6::Svg
  PRIVATE QCustomPlotQt6::QCustomPlotQt6 GIF::GIF)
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

# Thai line breaking: libthai's dictionary with the lessons' own words added, built here and
# compiled in at :/thai/thbrk.tri (session/thai_dictionary.cpp points libthai at it).
find_program(TRIETOOL trietool REQUIRED)
find_file(LIBTHAI_DICTIONARY thbrk.tri PATHS /usr/share/libthai NO_DEFAULT_PATH REQUIRED)
set(thai_words ${PROJECT_SOURCE_DIR}/lessons/thai-words.txt)
set(thai_dir ${CMAKE_CURRENT_BINARY_DIR}/thai)
add_custom_command(OUTPUT ${thai_dir}/thbrk.tri
  COMMAND ${CMAKE_COMMAND} -E make_directory ${thai_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${LIBTHAI_DICTIONARY} ${thai_dir}/thbrk.tri
  COMMAND sh -c "grep -v '^[#-]' \"$1\" | grep -v '^[[:space:]]*$' > \"$2\"" sh ${thai_words} ${thai_dir}/words.txt
  COMMAND sh -c "grep '^-' \"$1\" | cut -c2- > \"$2\"" sh ${thai_words} ${thai_dir}/not-words.txt
  COMMAND ${TRIETOOL} -p ${thai_dir} thbrk add-list -e utf-8 ${thai_dir}/words.txt
  COMMAND ${TRIETOOL} -p ${thai_dir} thbrk delete-list -e utf-8 ${thai_dir}/not-words.txt
  DEPENDS ${thai_words} ${LIBTHAI_DICTIONARY}
  COMMENT "Adding the lessons' Thai words to libthai's dictionary"
  VERBATIM)
set_source_files_properties(${thai_dir}/thbrk.tri PROPERTIES GENERATED TRUE)
qt_add_resources(cgstep_app thai PREFIX /thai BASE ${thai_dir} FILES ${thai_dir}/thbrk.tri)

# UI strings through Qt Linguist; the .qm files land at :/i18n/.
qt_add_translations(cgstep_app
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/cgstep_th.ts ${PROJECT_SOURCE_DIR}/translations/cgstep_en.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none
)

qt_add_executable(cgstep cli/main.cpp)
target_link_libraries(cgstep PRIVATE cgstep_app)

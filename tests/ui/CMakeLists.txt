# GUI tests (QTest). Each <name>_test.cpp is one executable. They need an X server: under
# scripts/test.sh the whole ctest runs inside xvfb-run; run alone, run_gui_test.sh starts one.
# QT_QPA_PLATFORM=xcb because Qt 6.4's QOpenGLWidget crashes on the offscreen platform.
file(GLOB ui_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${ui_test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE chaoreo_ui chaoreo_test_support Qt6::Test chaoreo_warnings)
  add_test(NAME ui.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh $<TARGET_FILE:${name}>)
  set_tests_properties(ui.${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1"
    LABELS ui TIMEOUT 120)
endforeach()

# These press shortcuts, which reach only the active window. With no window manager, another
# test's window can take the focus mid-test (seen once in a ctest -j2 run: a numpad key did
# not turn the view), so they run alone.
foreach(name camera_views_test first_hour_test main_window_test shortcut_sheet_test
             timeline_labels_test)
  set_tests_properties(ui.${name} PROPERTIES RUN_SERIAL TRUE)
endforeach()

# The variation workflow's own QTest tests (issue 7).
add_subdirectory(workflow)

# render-video runs the real programs: chaoreo-cli for the video, chaoreo for the screenshot.
foreach(name render_video_cli_test render_video_frame_test)
  if(TARGET ${name})
    target_compile_definitions(${name} PRIVATE CHAOREO_CLI="$<TARGET_FILE:chaoreo-cli>"
                               CHAOREO_GUI="$<TARGET_FILE:chaoreo>")
    add_dependencies(${name} chaoreo-cli chaoreo)
  endif()
endforeach()

# QTest tests of the variation workflow (ui/workflow): one executable per <name>_test.cpp.
file(GLOB workflow_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${workflow_test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE chaoreo_ui chaoreo_test_support Qt6::Test chaoreo_warnings)
  add_test(NAME ui.workflow.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../run_gui_test.sh $<TARGET_FILE:${name}>)
  set_tests_properties(ui.workflow.${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1" LABELS ui TIMEOUT 120)
endforeach()

# editor_cli_smoothing_test runs chaoreo-cli (train, vary, smooth) beside the editor's Smooth.
target_compile_definitions(editor_cli_smoothing_test PRIVATE
                           CHAOREO_CLI="$<TARGET_FILE:chaoreo-cli>")
add_dependencies(editor_cli_smoothing_test chaoreo-cli)

# Thin executables: argument parsing and wiring only; the work lives in core/ and ui/.
file(GLOB chaoreo_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
# render-video draws with OpenGL: in GUI builds chaoreo-cli links render/ (Qt Gui, FFmpeg)
# for that one command; without the GUI a stub says so (docs/architecture.md).
if(CHAOREO_BUILD_GUI)
  list(FILTER chaoreo_cli_sources EXCLUDE REGEX "render_video_unavailable\\.cpp$")
else()
  list(FILTER chaoreo_cli_sources EXCLUDE REGEX "render_video_command\\.cpp$")
endif()
add_executable(chaoreo-cli ${chaoreo_cli_sources})
target_link_libraries(chaoreo-cli PRIVATE chaoreo_core CLI11::CLI11 chaoreo_warnings)
if(CHAOREO_BUILD_GUI)
  target_link_libraries(chaoreo-cli PRIVATE chaoreo_render)
endif()
install(TARGETS chaoreo-cli RUNTIME DESTINATION bin)

if(CHAOREO_BUILD_GUI)
  # The scripted runs (--smoke-test, --screenshot, --bench-render, --workflow) drive a real
  # main window. They belong to the executable, not to the editor library (chaoreo_ui) that
  # the GUI tests link.
  file(GLOB chaoreo_scripted_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/scripted/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/gui/scripted/*.h)
  add_executable(chaoreo gui/main.cpp ${chaoreo_scripted_sources})
  target_link_libraries(chaoreo PRIVATE chaoreo_ui chaoreo_warnings)
  install(TARGETS chaoreo RUNTIME DESTINATION bin)
endif()

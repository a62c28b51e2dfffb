# Thin executables: argument parsing and wiring only; the work lives in core/ and ui/.
file(GLOB chaoreo_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(chaoreo-cli ${chaoreo_cli_sources})
target_link_libraries(chaoreo-cli PRIVATE chaoreo_core CLI11::CLI11 chaoreo_warnings)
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

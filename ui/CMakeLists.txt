# The editor as a library (main window, document, docks), so GUI tests can link it; the
# application target in app/ is only main.cpp. Each subfolder is one part of the window.
file(GLOB_RECURSE chaoreo_ui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(chaoreo_ui STATIC ${chaoreo_ui_sources})
target_include_directories(chaoreo_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(chaoreo_ui
  PUBLIC chaoreo_render Qt6::Widgets Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Svg Qt6::Multimedia
  PRIVATE chaoreo_warnings)

set(icon_dir ${PROJECT_SOURCE_DIR}/resources/icons)
file(GLOB chaoreo_icon_files CONFIGURE_DEPENDS ${icon_dir}/*.svg)
qt_add_resources(chaoreo_ui "chaoreo_icons" PREFIX "/icons" BASE ${icon_dir}
                 FILES ${chaoreo_icon_files})
chaoreo_precompile(chaoreo_ui ${chaoreo_pch_core} <QtWidgets> <QUndoCommand>)

# The demo's dance take (resources/demo): found beside the installed executable
# (packaging/CMakeLists.txt installs it), else in the source tree. Only demo_files.cpp needs
# the paths, so only it gets them (the other sources keep their flags and their cache).
include(GNUInstallDirs)
file(RELATIVE_PATH demo_dir_from_bin ${CMAKE_INSTALL_PREFIX}/bin  # app/CMakeLists.txt
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/chaoreo/demo)
set_source_files_properties(app/demo_files.cpp PROPERTIES
  COMPILE_DEFINITIONS
    "CHAOREO_DEMO_DIR_FROM_BIN=\"${demo_dir_from_bin}\";CHAOREO_SOURCE_DEMO_DIR=\"${PROJECT_SOURCE_DIR}/resources/demo\""
  SKIP_PRECOMPILE_HEADERS ON)
# The user guide (docs/*.md and their pictures), found the same way (ui/help/user_guide_window).
file(RELATIVE_PATH docs_dir_from_bin ${CMAKE_INSTALL_PREFIX}/bin
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/chaoreo/docs)
set_source_files_properties(help/user_guide_window.cpp PROPERTIES
  COMPILE_DEFINITIONS
    "CHAOREO_DOCS_DIR_FROM_BIN=\"${docs_dir_from_bin}\";CHAOREO_SOURCE_DOCS_DIR=\"${PROJECT_SOURCE_DIR}/docs\""
  SKIP_PRECOMPILE_HEADERS ON)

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

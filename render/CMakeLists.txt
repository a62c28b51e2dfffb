# OpenGL 3.3 core drawing of skeletons, ground, onion skins and trails. Needs a current
# OpenGL context but no widgets: the editor's viewer and the offscreen benchmark both use it.
file(GLOB_RECURSE chaoreo_render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(chaoreo_render STATIC ${chaoreo_render_sources})
target_include_directories(chaoreo_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(chaoreo_render
  PUBLIC chaoreo_core chaoreo_video Qt6::Gui Qt6::OpenGL glm::glm
  PRIVATE chaoreo_warnings)
# GLM's experimental extensions (quaternion helpers) need this switch.
target_compile_definitions(chaoreo_render PUBLIC GLM_ENABLE_EXPERIMENTAL GLM_FORCE_CXX17)

set(shader_dir ${PROJECT_SOURCE_DIR}/resources/shaders)
file(GLOB chaoreo_shader_files CONFIGURE_DEPENDS ${shader_dir}/*.vert ${shader_dir}/*.frag)
qt_add_resources(chaoreo_render "chaoreo_shaders" PREFIX "/shaders" BASE ${shader_dir}
                 FILES ${chaoreo_shader_files})

# The model library: motion, file I/O, quantization, grammar, search, chaos, project.
# No Qt. Each subfolder is one module; sources are picked up per folder so that modules
# can grow without everyone editing one list.
file(GLOB_RECURSE chaoreo_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# core/video is its own library (below), so that only what encodes video links FFmpeg.
list(FILTER chaoreo_core_sources EXCLUDE REGEX "/core/video/")
add_library(chaoreo_core STATIC ${chaoreo_core_sources})
target_include_directories(chaoreo_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(chaoreo_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
  PRIVATE chaoreo_warnings FastFloat::fast_float nanoflann::nanoflann assimp::assimp)
target_compile_definitions(chaoreo_core PUBLIC CHAOREO_VERSION="${PROJECT_VERSION}")
set_target_properties(chaoreo_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(video)

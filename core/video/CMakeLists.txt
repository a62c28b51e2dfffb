# Video encoding (MP4, H.264 via libx264, AAC sound) with FFmpeg's libraries from Debian.
# No Qt. A library of its own so that chaoreo_core and the tools that do not write video
# (the fuzzers, most of chaoreo-cli's tests) do not link FFmpeg.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale
                  libswresample)
file(GLOB chaoreo_video_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(chaoreo_video STATIC ${chaoreo_video_sources})
target_link_libraries(chaoreo_video PUBLIC chaoreo_core PRIVATE PkgConfig::FFMPEG chaoreo_warnings)
set_target_properties(chaoreo_video PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The model library: motion, file I/O, quantization, grammar, search, chaos, variation, project.
# No Qt. Each subfolder is one module; sources are picked up per folder so that modules
# can grow without everyone editing one list.
file(GLOB_RECURSE chaoreo_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# core/video is its own library (below), so that only what encodes video links FFmpeg.
list(FILTER chaoreo_core_sources EXCLUDE REGEX "/core/video/")
add_library(chaoreo_core STATIC ${chaoreo_core_sources})
target_include_directories(chaoreo_core PUBLIC ${PROJECT_SOURCE_DIR})
# core/audio: libsndfile decodes (WAV, FLAC, Ogg, MP3 via mpg123), aubio finds the beats,
# Rubber Band plays the music slower or faster with its pitch kept.
# Their headers sit in /usr/include; only the libraries are added, so no core compile line
# changes (pkg-config's -I/usr/include/opus would rebuild every core object for everyone).
find_library(CHAOREO_SNDFILE_LIBRARY sndfile REQUIRED)
find_library(CHAOREO_AUBIO_LIBRARY aubio REQUIRED)
find_path(CHAOREO_SNDFILE_INCLUDE sndfile.h REQUIRED)
find_path(CHAOREO_AUBIO_INCLUDE aubio/aubio.h REQUIRED)
find_library(CHAOREO_RUBBERBAND_LIBRARY rubberband REQUIRED)
find_path(CHAOREO_RUBBERBAND_INCLUDE rubberband/RubberBandStretcher.h REQUIRED)
target_link_libraries(chaoreo_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
  PRIVATE chaoreo_warnings FastFloat::fast_float nanoflann::nanoflann assimp::assimp
          ${CHAOREO_SNDFILE_LIBRARY} ${CHAOREO_AUBIO_LIBRARY} ${CHAOREO_RUBBERBAND_LIBRARY})
target_compile_definitions(chaoreo_core PUBLIC CHAOREO_VERSION="${PROJECT_VERSION}")
set_target_properties(chaoreo_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
chaoreo_precompile(chaoreo_core ${chaoreo_pch_core})
if(CHAOREO_SANITIZE)
  # The sanitizer suite spends most of its time inside core's Eigen loops (fills and training
  # on the real corpus); unoptimised, those run several times slower under ASan. -O1 keeps
  # the reports exact (no inlining across the checks that matter) and is what the ASan manual
  # advises. Only core: the tests stay -O0, where GCC 12 raises false -Wmaybe-uninitialized
  # errors in libstdc++'s <regex> at -O1 (GCC bug 105562).
  target_compile_options(chaoreo_core PRIVATE -O1)
endif()

add_subdirectory(video)

find_package(GTest REQUIRED)
include(GoogleTest)

# Finds ../shared/corpus (or $CHAOREO_CORPUS) for tests and benchmarks alike.
add_library(chaoreo_test_support STATIC support/corpus.cpp support/genre_corpus.cpp
            support/run_command.cpp support/synthetic_music.cpp
            support/guarded_run.cpp)
target_include_directories(chaoreo_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(chaoreo_test_support PRIVATE CHAOREO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(chaoreo_test_support PUBLIC chaoreo_core ${CHAOREO_SNDFILE_LIBRARY} PRIVATE chaoreo_warnings)

# Core unit tests mirror core/: tests/core/<module>/<file>_test.cpp.
file(GLOB_RECURSE core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(chaoreo_core_tests ${core_test_sources})
target_link_libraries(chaoreo_core_tests PRIVATE chaoreo_core chaoreo_video chaoreo_test_support GTest::gtest_main
                      GTest::gmock chaoreo_warnings)
gtest_discover_tests(chaoreo_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
chaoreo_precompile(chaoreo_core_tests ${chaoreo_pch_core} <gtest/gtest.h> <gmock/gmock.h>)

# CLI tests run the real chaoreo-cli binary.
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(cli_test_sources)
  add_executable(chaoreo_cli_tests ${cli_test_sources})
  target_link_libraries(chaoreo_cli_tests PRIVATE chaoreo_core chaoreo_test_support GTest::gtest_main chaoreo_warnings)
  target_compile_definitions(chaoreo_cli_tests PRIVATE CHAOREO_CLI="$<TARGET_FILE:chaoreo-cli>")
  add_dependencies(chaoreo_cli_tests chaoreo-cli)
  chaoreo_precompile(chaoreo_cli_tests ${chaoreo_pch_std} <gtest/gtest.h>)
  gtest_discover_tests(chaoreo_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
endif()

# Golden outputs of the CLI on the shared corpus (tests/golden/golden.sh; regenerate with
# `tests/golden/golden.sh build/ci/app/chaoreo-cli --update`). The hashes are of an optimised
# build, so the test is registered for those only (not the sanitizer build).
if(CMAKE_BUILD_TYPE MATCHES "^(RelWithDebInfo|Release)$")
  add_test(NAME golden.cli
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.sh $<TARGET_FILE:chaoreo-cli>)
  set_tests_properties(golden.cli PROPERTIES LABELS "cli;golden" TIMEOUT 120)
endif()

# render/ without OpenGL: what the renderer submits for a scene (tests/render mirrors render/).
if(CHAOREO_BUILD_GUI)
  file(GLOB_RECURSE render_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
  add_executable(chaoreo_render_tests ${render_test_sources})
  target_link_libraries(chaoreo_render_tests PRIVATE chaoreo_render GTest::gtest_main
                        chaoreo_warnings)
  gtest_discover_tests(chaoreo_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)
endif()

if(CHAOREO_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
if(CHAOREO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
# Fuzz targets always build as replay tests; libFuzzer binaries only with clang (preset fuzz).
add_subdirectory(fuzz)

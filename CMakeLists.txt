cmake_minimum_required(VERSION 3.25)
project(Chaoreo VERSION 0.1.0 DESCRIPTION "Choreography editor: dance grammars and chaotic variations"
        HOMEPAGE_URL "https://example.invalid/chaoreo" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CHAOREO_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(CHAOREO_BUILD_GUI "Build render/, ui/ and the chaoreo editor (needs Qt 6)" ON)
option(CHAOREO_BUILD_TESTS "Build the test suite" ON)
option(CHAOREO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CHAOREO_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(CHAOREO_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

# Warnings for our own targets only; third-party headers come in as SYSTEM.
add_library(chaoreo_warnings INTERFACE)
target_compile_options(chaoreo_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                       -Wold-style-cast -Wcast-align -Woverloaded-virtual)
if(CHAOREO_WERROR)
  target_compile_options(chaoreo_warnings INTERFACE -Werror)
endif()
if(CHAOREO_BUILD_FUZZERS)
  # Instrument every library for coverage so libFuzzer can see inside core/.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CHAOREO_SANITIZE)
  # Unoptimised, with line tables only (-g1): full debug info of the Eigen-heavy sources made
  # this build half again slower, and reports need only file:line.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

include(${PROJECT_SOURCE_DIR}/cmake/ChaoreoBuildSpeed.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(FastFloat REQUIRED)
find_package(nanoflann REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(assimp REQUIRED)

add_subdirectory(core)
if(CHAOREO_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Svg Concurrent Multimedia Test)
  find_package(glm REQUIRED)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(CHAOREO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_subdirectory(packaging)

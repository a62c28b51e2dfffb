# Fuzz targets: each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput.
# - With clang (CHAOREO_BUILD_FUZZERS, preset "fuzz") they link libFuzzer: fuzz_<name>.
# - With any compiler they link a replay driver, and CTest replays the seeds and every input
#   fuzzing ever found (regressions/<name>/) so those stay fixed.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  string(REPLACE "_fuzz" "" name ${name})
  if(CHAOREO_BUILD_FUZZERS)
    add_executable(fuzz_${name} ${source})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${name} PRIVATE chaoreo_core)
  endif()
  add_executable(replay_${name} ${source} replay_main.cpp)
  target_link_libraries(replay_${name} PRIVATE chaoreo_core chaoreo_warnings)
  add_test(NAME fuzz_replay_${name}
           COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz)
endforeach()

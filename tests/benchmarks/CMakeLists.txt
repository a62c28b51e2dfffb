# One Google Benchmark program per file: bench_<name>. They print figures; nothing asserts time.
find_package(benchmark REQUIRED)
file(GLOB benchmark_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cpp)
foreach(source ${benchmark_sources})
  get_filename_component(name ${source} NAME_WE)
  string(REPLACE "_benchmark" "" name ${name})
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE chaoreo_core chaoreo_test_support benchmark::benchmark
                        chaoreo_warnings)
endforeach()
if(TARGET bench_bvh_parse)
  target_link_libraries(bench_bvh_parse PRIVATE assimp::assimp)
endif()
# Not a benchmark: writes the synthetic 100-hour library of scripts/hundred_hour_training.sh.
add_executable(make_hundred_hour_corpus hundred_hour_corpus.cpp)
target_link_libraries(make_hundred_hour_corpus PRIVATE chaoreo_core chaoreo_test_support
                      chaoreo_warnings)

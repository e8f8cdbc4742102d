# Google Benchmark kernels (not tests: run them by hand, see README "Performance").
file(GLOB papilio_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(papilio_bench_sources)
  add_executable(papilio_bench ${papilio_bench_sources})
  target_link_libraries(papilio_bench PRIVATE papilio::papilio benchmark::benchmark_main)
endif()

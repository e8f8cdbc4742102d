# Google Benchmark kernels (not tests: run them by hand, see README "Performance").
file(GLOB papilio_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(papilio_bench_sources)
  add_executable(papilio_bench ${papilio_bench_sources})
  target_link_libraries(papilio_bench PRIVATE papilio::papilio benchmark::benchmark_main)
endif()

# The fill's gap benchmark on the shared and synthetic flights (docs/algorithms.md figures).
add_executable(papilio_fill_eval fill_eval.cpp ${PROJECT_SOURCE_DIR}/tests/support/fill_eval.cpp)
target_include_directories(papilio_fill_eval PRIVATE ${PROJECT_SOURCE_DIR}/tests)
get_filename_component(papilio_eval_shared "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
target_compile_definitions(papilio_fill_eval PRIVATE PAPILIO_SHARED_DIR="${papilio_eval_shared}")
target_link_libraries(papilio_fill_eval PRIVATE papilio::papilio)

# libFuzzer harnesses, one per reader plus one for `process` (docs/robustness.md; run by
# scripts/fuzz). Built only with PAPILIO_FUZZ=ON (preset asan: clang-16, ASan + UBSan).
# Each harness is one small .cpp calling a function of fuzz_support.hpp, which the regression test
# tests/unit/io/fuzz_regressions_test.cpp calls too on every file of tests/fuzz/regressions/.
set(papilio_fuzz_harnesses txt tsv csv vicon motive dltdv anipose dlc3d layout trc c3d process)
foreach(name IN LISTS papilio_fuzz_harnesses)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(fuzz_${name} PRIVATE papilio::papilio papilio_warnings papilio_sanitizers)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# Seed corpora: every shared capture rewritten in every format (scripts/fuzz runs it in a temp dir).
add_executable(papilio_fuzz_seeds make_seeds.cpp)
target_include_directories(papilio_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(papilio_fuzz_seeds PRIVATE papilio::papilio papilio_warnings papilio_sanitizers)
add_custom_target(papilio_fuzz DEPENDS papilio_fuzz_seeds)
foreach(name IN LISTS papilio_fuzz_harnesses)
  add_dependencies(papilio_fuzz fuzz_${name})
endforeach()

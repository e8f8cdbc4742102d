# Warnings and sanitizers as INTERFACE targets, applied to papilio's own code only.
add_library(papilio_warnings INTERFACE)
target_compile_options(papilio_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor)

# PAPILIO_SANITIZE: sanitizers to build with, e.g. address,undefined (preset asan). Every report is
# fatal (-fno-sanitize-recover=all), so a finding fails the test or fuzz run that triggered it.
set(PAPILIO_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
add_library(papilio_sanitizers INTERFACE)
if(PAPILIO_SANITIZE)
  target_compile_options(papilio_sanitizers INTERFACE -fsanitize=${PAPILIO_SANITIZE} -fno-sanitize-recover=all
                         -fno-omit-frame-pointer)
  target_link_options(papilio_sanitizers INTERFACE -fsanitize=${PAPILIO_SANITIZE} -fno-sanitize-recover=all)
endif()

# PAPILIO_FUZZ: the libFuzzer harnesses of tests/fuzz (clang only). The library is compiled with
# coverage instrumentation for libFuzzer (-fsanitize=fuzzer-no-link); the harness executables link
# libFuzzer's main (-fsanitize=fuzzer). The test suite links the same library: the instrumentation
# hooks are then served by the sanitizer runtime and cost little.
option(PAPILIO_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang, with PAPILIO_SANITIZE)" OFF)
add_library(papilio_fuzz_coverage INTERFACE)
if(PAPILIO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "papilio: PAPILIO_FUZZ needs clang (libFuzzer); use the asan preset (clang++-16)")
  endif()
  target_compile_options(papilio_fuzz_coverage INTERFACE -fsanitize=fuzzer-no-link)
  target_link_options(papilio_fuzz_coverage INTERFACE -fsanitize=fuzzer-no-link)
endif()

cmake_minimum_required(VERSION 3.25)
project(papilio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PAPILIO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PAPILIO_BUILD_BENCH "Build the Google Benchmark kernels" ON)

include(cmake/warnings.cmake)
include(cmake/dependencies.cmake)
include(cmake/precompiled.cmake)

add_subdirectory(src)
add_subdirectory(app)

if(PAPILIO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PAPILIO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Every dependency comes from a Debian package (scripts/setup installs them). A missing one stops
# the configure step with the package to install: no feature is dropped silently.
macro(papilio_require found package)
  if(NOT ${found})
    message(FATAL_ERROR "papilio: missing dependency; run scripts/setup (Debian package ${package})")
  endif()
endmacro()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# FFT: Eigen's FFT module (unsupported/Eigen/FFT, kissfft-based, MPL-2.0, double precision), part of
# libeigen3-dev; Debian's libkissfft-dev only ships a float build.
# XGBoost's C API (libxgboost-dev) ships no CMake package: find its header and library.
find_path(XGBOOST_INCLUDE_DIR xgboost/c_api.h)
find_library(XGBOOST_LIBRARY xgboost)
papilio_require(XGBOOST_INCLUDE_DIR libxgboost-dev)
papilio_require(XGBOOST_LIBRARY libxgboost-dev)
add_library(papilio_xgboost INTERFACE)
target_include_directories(papilio_xgboost SYSTEM INTERFACE ${XGBOOST_INCLUDE_DIR})
target_link_libraries(papilio_xgboost INTERFACE ${XGBOOST_LIBRARY})

if(PAPILIO_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(PAPILIO_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# tinygltf (libtinygltf-dev): the independent glTF reader of the export tests.
if(PAPILIO_BUILD_TESTS)
  find_package(TinyGLTF REQUIRED)
endif()

# The report stage's tools: node + web/node_modules (esbuild, three, uPlot) bundled and embedded,
# and gnuplot (gnuplot-nox) for `papilio plot`.
include(${CMAKE_CURRENT_LIST_DIR}/report.cmake)

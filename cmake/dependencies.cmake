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

# tcmalloc (libgoogle-perftools-dev, through pkg-config): the executable's allocator
# (app/CMakeLists.txt); sanitizer builds keep their own.
if(NOT PAPILIO_SANITIZE)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TCMALLOC IMPORTED_TARGET libtcmalloc_minimal)
  papilio_require(TCMALLOC_FOUND libgoogle-perftools-dev)
endif()

# tinygltf (libtinygltf-dev): the independent glTF reader of the export tests.
if(PAPILIO_BUILD_TESTS)
  find_package(TinyGLTF REQUIRED)
endif()

# The report stage's tools: node + web/node_modules (esbuild, three, uPlot) bundled and embedded,
# and gnuplot (gnuplot-nox) for `papilio plot`.
include(${CMAKE_CURRENT_LIST_DIR}/report.cmake)

# The Python package (python/): pybind11 (pybind11-dev), Debian's interpreter with its headers
# (python3-dev) and numpy (python3-numpy). /usr/bin/python3 is chosen over any other python3 on
# PATH (a pyenv or venv one lacks Debian's numpy, pandas, matplotlib and pytest); the tests run the
# interpreter found here. -DPython3_EXECUTABLE=... picks another.
if(PAPILIO_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the papilio package")
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
  papilio_require(Python3_Interpreter_FOUND python3)
  papilio_require(Python3_Development.Module_FOUND python3-dev)
  papilio_require(Python3_NumPy_FOUND python3-numpy)
  find_package(pybind11 2.6 CONFIG)
  papilio_require(pybind11_FOUND pybind11-dev)
  # site-packages of that interpreter, relative to the install prefix when it lies inside it
  # (Debian: /usr/local/lib/python3.11/dist-packages for the default prefix /usr/local).
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                  OUTPUT_VARIABLE papilio_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(papilio_site "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
  cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${papilio_platlib}" NORMALIZE papilio_platlib_in_prefix)
  if(papilio_platlib_in_prefix)
    file(RELATIVE_PATH papilio_site ${CMAKE_INSTALL_PREFIX} ${papilio_platlib})
  endif()
  set(PAPILIO_PYTHON_INSTALL_DIR "${papilio_site}" CACHE PATH "Where cmake --install puts the papilio package")
  # The Python tests: pytest, pandas and matplotlib (the notebook), nbconvert and ipykernel (it runs
  # the notebook headless), all of that interpreter.
  if(PAPILIO_BUILD_TESTS)
    foreach(module_package IN ITEMS pytest:python3-pytest pandas:python3-pandas matplotlib:python3-matplotlib
                                    nbconvert:jupyter-nbconvert ipykernel:python3-ipykernel)
      string(REPLACE ":" ";" pair ${module_package})
      list(GET pair 0 module)
      list(GET pair 1 package)
      execute_process(COMMAND ${Python3_EXECUTABLE} -c "import ${module}" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
      if(missing)
        message(FATAL_ERROR "papilio: missing dependency; run scripts/setup (Debian package ${package}: "
                            "${Python3_EXECUTABLE} cannot import ${module})")
      endif()
    endforeach()
  endif()
endif()

# One GoogleTest binary for the unit, property, golden and CLI tests. Files are picked up by glob,
# so a new test file needs no edit here. Tests that read ../shared fail loudly when it is missing.
file(GLOB_RECURSE papilio_test_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(papilio_tests ${papilio_test_sources})
target_include_directories(papilio_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(papilio_tests PRIVATE papilio::papilio GTest::gtest_main GTest::gmock
                      papilio_warnings papilio_sanitizers papilio_xgboost TinyGLTF::TinyGLTF)
get_filename_component(papilio_shared_dir "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
set(PAPILIO_SHARED_DIR "${papilio_shared_dir}" CACHE PATH "The shared/ folder with the reference data")
target_compile_definitions(papilio_tests PRIVATE
  PAPILIO_SHARED_DIR="${PAPILIO_SHARED_DIR}"
  PAPILIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PAPILIO_BINARY="$<TARGET_FILE:papilio>")
add_dependencies(papilio_tests papilio)
papilio_precompile(papilio_tests <gtest/gtest.h>)

include(GoogleTest)
gtest_discover_tests(papilio_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The executable links its allocator (app/CMakeLists.txt) directly: a change of link flags or
# targets could lose it without a word. Sanitizer builds keep their own allocator.
if(NOT PAPILIO_SANITIZE)
  add_test(NAME build.papilio_links_tcmalloc
           COMMAND sh -c "readelf -d \"$<TARGET_FILE:papilio>\" | grep NEEDED | grep -q 'libtcmalloc_minimal\\.so'")
endif()

# Browser (headless Chromium) and glTF-validator tests of the report stage.
add_subdirectory(browser)

# libFuzzer harnesses (preset asan, PAPILIO_FUZZ=ON; run by scripts/fuzz).
if(PAPILIO_FUZZ)
  add_subdirectory(fuzz)
endif()

# pytest and the notebook (the Python package, python/).
if(PAPILIO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

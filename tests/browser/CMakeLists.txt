# Browser and validator tests of the report stage, run by ctest: a fixture program writes the
# report of a synthetic flight plus its .glb and .bvh; node scripts open the report in headless
# Chromium (playwright-core, Debian's /usr/bin/chromium) and run the Khronos glTF validator.
# Screenshots land in the build tree: build/tests/browser/artefacts/.
add_executable(papilio_report_fixture write_fixture.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/report_fixture.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/flapping_flight.cpp)
target_include_directories(papilio_report_fixture PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(papilio_report_fixture PRIVATE papilio::papilio papilio_warnings papilio_sanitizers)

set(papilio_artefacts ${CMAKE_CURRENT_BINARY_DIR}/artefacts)
add_test(NAME browser.fixture COMMAND papilio_report_fixture ${papilio_artefacts}/fixture)
set_tests_properties(browser.fixture PROPERTIES FIXTURES_SETUP papilio_browser_fixture)

add_test(NAME browser.report_in_chromium
         COMMAND ${PAPILIO_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.mjs
                 ${papilio_artefacts}/fixture/report.html ${papilio_artefacts}/fixture 7)
add_test(NAME browser.glb_passes_khronos_validator
         COMMAND ${PAPILIO_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.mjs ${papilio_artefacts}/fixture/flight.glb)
set_tests_properties(browser.report_in_chromium browser.glb_passes_khronos_validator PROPERTIES
                     FIXTURES_REQUIRED papilio_browser_fixture TIMEOUT 120 RESOURCE_LOCK chromium)

file(GLOB papilio_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(papilio ${papilio_app_sources})
target_include_directories(papilio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
papilio_precompile(papilio <CLI/CLI.hpp>)
target_link_libraries(papilio PRIVATE papilio::papilio CLI11::CLI11 papilio_warnings papilio_sanitizers)

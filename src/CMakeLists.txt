# One static library, libpapilio.a, built from one folder per pipeline stage. A new .cpp in a stage
# folder is picked up without editing this file. Which stage may include which is written in
# ARCHITECTURE.md and checked by the test `architecture.include_rules`.
set(PAPILIO_STAGES core io clean fill smooth tune analyze report synth pipeline)
set(papilio_sources "")
foreach(stage IN LISTS PAPILIO_STAGES)
  file(GLOB_RECURSE stage_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
  list(APPEND papilio_sources ${stage_sources})
endforeach()

add_library(papilio_lib STATIC ${papilio_sources})
add_library(papilio::papilio ALIAS papilio_lib)
set_target_properties(papilio_lib PROPERTIES OUTPUT_NAME papilio)
target_include_directories(papilio_lib PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(papilio_lib
  PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE papilio_warnings papilio_sanitizers papilio_fuzz_coverage papilio_xgboost)
papilio_precompile(papilio_lib)
target_compile_definitions(papilio_lib PUBLIC PAPILIO_VERSION="${PROJECT_VERSION}")

# The Python extension module links this static library into a shared object: position-independent
# code. -fno-semantic-interposition keeps GCC inlining and binding the library's own functions
# locally as without -fPIC (measured in docs/performance.md: no loss).
if(PAPILIO_BUILD_PYTHON)
  set_target_properties(papilio_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(papilio_lib PRIVATE -fno-semantic-interposition)
  endif()
endif()

file(GLOB papilio_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(papilio ${papilio_app_sources})
target_include_directories(papilio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
papilio_precompile(papilio <CLI/CLI.hpp>)
target_link_libraries(papilio PRIVATE papilio::papilio CLI11::CLI11 papilio_warnings papilio_sanitizers)

# The executable's allocator: gperftools' tcmalloc (minimal). A 1 M-frame fill makes millions of
# small short-lived allocations (each gap's predictors build their knot lists, splines and residual
# memos); glibc's malloc spent ~10% of the run in them. Measured (docs/performance.md): fill
# 1.92-1.96 s -> 1.67-1.76 s, whole process 2.89-2.93 s -> 2.59-2.69 s, peak memory 295 -> 254 MB.
# Only the executable: the library and the Python module leave their users' allocator alone, and
# sanitizer builds keep theirs. --no-as-needed (pushed and popped): nothing calls tcmalloc by name, so a linker that
# drops unreferenced libraries would otherwise drop it (tests/cli checks it is linked).
if(NOT PAPILIO_SANITIZE)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TCMALLOC REQUIRED IMPORTED_TARGET libtcmalloc_minimal)
  target_link_libraries(papilio PRIVATE -Wl,--push-state,--no-as-needed PkgConfig::TCMALLOC -Wl,--pop-state)
endif()

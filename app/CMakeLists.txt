file(GLOB papilio_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(papilio ${papilio_app_sources})
target_include_directories(papilio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
papilio_precompile(papilio <CLI/CLI.hpp>)
target_link_libraries(papilio PRIVATE papilio::papilio CLI11::CLI11 papilio_warnings papilio_sanitizers)

# The executable's allocator: gperftools' tcmalloc (minimal). A 1 M-frame fill makes millions of
# small short-lived allocations (each gap's predictors build their knot lists, splines and residual
# memos); glibc's malloc spent ~10% of the run in them (docs/performance.md: fill and whole process
# about 12% faster, page faults 11.9k -> 3.2k). Only the executable: the library and the Python
# module leave their users' allocator alone, and sanitizer builds keep theirs. It comes before libc
# on the link line and defines malloc and free, which every object references, so even a linker
# that drops unreferenced libraries keeps it; the ctest build.papilio_links_tcmalloc checks.
if(NOT PAPILIO_SANITIZE)
  target_link_libraries(papilio PRIVATE PkgConfig::TCMALLOC)
endif()

# PAPILIO_PCH: precompile the heavy third-party and standard headers once per target instead of
# parsing them in each of ~190 translation units (Eigen, fmt, nlohmann-json, GoogleTest, CLI11).
# It only saves build time (CI builds the project twice on 2 cores); every file still includes what
# it uses, which a build with -DPAPILIO_PCH=OFF checks.
option(PAPILIO_PCH "Precompile the heavy third-party headers" ON)

set(papilio_pch_common
  <algorithm> <array> <cmath> <cstddef> <filesystem> <functional> <map> <optional> <span> <string>
  <string_view> <vector> <Eigen/Core> <Eigen/Geometry> <fmt/format.h> <nlohmann/json.hpp>)

# papilio_precompile(TARGET [HEADER...]): the common set plus the target's own heavy headers.
function(papilio_precompile target)
  if(PAPILIO_PCH)
    target_precompile_headers(${target} PRIVATE ${papilio_pch_common} ${ARGN})
    # From a precompiled header GCC 12 no longer treats libstdc++ as a system header, and reports
    # its false positives in inlined std::string code (-Warray-bounds, -Wstringop-overflow/overread,
    # -Wrestrict; seen in c3d_reader.cpp, the CLI and tests). Bounds are checked by ASan in CI.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread -Wno-restrict)
    endif()
  endif()
endfunction()

#pragma once
// The report's JavaScript and CSS (web/src bundled by esbuild), embedded at build time by
// cmake/web_bundle.cmake. Private to src/report.
#include <string_view>

namespace papilio::report::detail {

std::string_view bundle_js();   // safe to inline in <script> (no "</script")
std::string_view bundle_css();  // safe to inline in <style>
const char* gnuplot_program();  // absolute path of gnuplot found at configure time

}  // namespace papilio::report::detail

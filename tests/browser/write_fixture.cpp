// Writes the browser-test inputs into a folder: report.html (the synthetic flight with filled
// gaps, raw against processed), flight.glb and flight.bvh. Usage: papilio_report_fixture OUT_DIR
#include <cstdio>
#include <filesystem>

#include <papilio/report/animation_export.hpp>
#include <papilio/report/html_report.hpp>

#include "support/report_fixture.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: papilio_report_fixture OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const auto f = papilio::test::make_report_fixture();
  if (auto s = papilio::report::write_html(dir / "report.html", f.processed, &f.raw, f.extras); !s) {
    std::fprintf(stderr, "%s\n", s.error().message.c_str());
    return 1;
  }
  for (const char* name : {"flight.glb", "flight.bvh"}) {
    if (auto r = papilio::report::export_animation(f.processed, dir / name); !r) {
      std::fprintf(stderr, "%s\n", r.error().message.c_str());
      return 1;
    }
  }
  return 0;
}

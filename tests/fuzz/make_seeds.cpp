// papilio_fuzz_seeds OUT_DIR FILE...: the seed corpora of scripts/fuzz. Each FILE (the shared
// captures) is copied unchanged into OUT_DIR/<format>/ of the reader its extension picks, and when
// that reader accepts it, rewritten by every other format's writer into OUT_DIR/<format>/ (so the
// formats without shared samples, QTM TSV and papilio CSV, get seeds with real gaps);
// OUT_DIR/process/ gets the accepted files within the process harness's bounds (fuzz_support.hpp).
// Files whose extension no reader claims are skipped. Exit 1 when no seed at all was written.
#include <cstdio>
#include <filesystem>
#include <string>

#include <papilio/core/atomic_file.hpp>

#include "fuzz/fuzz_support.hpp"

namespace fs = std::filesystem;
using namespace papilio;

namespace {

int g_written = 0;

void put(const fs::path& dir, const std::string& name, std::string_view bytes) {
  fs::create_directories(dir);
  if (write_file_atomic(dir / name, bytes)) ++g_written;
}

void seed_from(const fs::path& out, const fs::path& file) {
  auto bytes = read_file(file);
  if (!bytes || bytes->empty()) return;
  std::string ext = file.extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  auto format = io::choose_reader(file.string(), ext, std::string_view(*bytes).substr(0, 4096), std::nullopt);
  if (!format) return;
  const std::string stem = file.stem().string();
  put(out / std::string((*format)->name), stem + "." + ext, *bytes);  // rejected files are seeds too
  io::ParseContext context;
  context.source = file.string();
  auto capture = io::parse_capture(**format, *bytes, context);
  if (!capture) return;
  if (capture->n_frames() <= fuzz::k_process_max_frames && capture->n_markers() <= fuzz::k_process_max_markers)
    put(out / "process", stem + "." + ext, *bytes);
  for (const io::FormatEntry& writer : io::format_table()) {
    if (&writer == *format || writer.format == nullptr) continue;
    if (auto text = writer.format(*capture, io::NumberFormat{})) put(out / std::string(writer.name), stem + "." + std::string(writer.extension), *text);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: papilio_fuzz_seeds OUT_DIR FILE...\n");
    return 2;
  }
  const fs::path out = argv[1];
  for (int i = 2; i < argc; ++i) seed_from(out, argv[i]);
  std::fprintf(stderr, "papilio_fuzz_seeds: %d seed files in %s\n", g_written, out.c_str());
  return g_written > 0 ? 0 : 1;
}

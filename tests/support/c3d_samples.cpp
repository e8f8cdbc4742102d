#include "support/c3d_samples.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "support/paths.hpp"

namespace papilio::test {

std::string read_binary(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Capture load_c3d(const std::string& relative, io::C3dInfo* info) {
  const std::string bytes = read_binary(shared_path("data/c3d/" + relative));
  auto capture = io::parse_c3d(byte_span(bytes), relative, info);
  if (!capture) throw std::runtime_error(capture.error().message);
  return std::move(*capture);
}

std::size_t total_missing(const Capture& capture) {
  std::size_t n = 0;
  for (std::size_t m = 0; m < capture.n_markers(); ++m) n += capture.missing_count(m);
  return n;
}

double max_position_difference(const Capture& a, const Capture& b) {
  constexpr double k_inf = std::numeric_limits<double>::infinity();
  if (a.n_frames() != b.n_frames() || a.n_markers() != b.n_markers()) return k_inf;
  double worst = 0.0;
  for (std::size_t m = 0; m < a.n_markers(); ++m) {
    if (a.marker(m).name != b.marker(m).name) return k_inf;
    for (std::size_t f = 0; f < a.n_frames(); ++f) {
      if (a.is_missing(f, m) != b.is_missing(f, m)) return k_inf;
      if (!a.is_missing(f, m)) worst = std::max(worst, (a.position(f, m) - b.position(f, m)).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

}  // namespace papilio::test

#include <papilio/io/inspect.hpp>

#include <iterator>

#include <fmt/format.h>

#include <papilio/core/atomic_file.hpp>
#include <papilio/io/format_registry.hpp>
#include <papilio/core/html_text.hpp>

namespace papilio::io {

MarkerSummary summarize_marker(const Capture& capture, std::size_t marker) {
  MarkerSummary s{capture.marker(marker).name, capture.marker(marker).role};
  s.solved_frames = capture.count_fill(marker, FillMethod::solved);
  std::size_t run = 0;
  for (std::size_t f = 0; f <= capture.n_frames(); ++f) {
    if (f < capture.n_frames() && capture.is_missing(f, marker)) {
      ++run;
      ++s.missing_frames;
      continue;
    }
    if (run > 0) ++s.gaps;
    s.longest_gap_frames = std::max(s.longest_gap_frames, run);
    run = 0;
  }
  return s;
}

CaptureSummary summarize(const Capture& capture) {
  CaptureSummary s;
  s.metadata = capture.metadata;
  const auto take = [&](const std::string& key, const std::string& fallback) {
    auto it = s.metadata.find(key);
    if (it == s.metadata.end()) return fallback;
    std::string value = it->second;
    s.metadata.erase(it);
    return value;
  };
  s.format = take("format", "unknown");
  s.source = take("source", "");
  s.units = take("units", "mm");
  s.up_axis = take("up_axis", "+z");
  s.rate_hz = capture.rate_hz();
  s.frames = capture.n_frames();
  s.duration_s = capture.duration_s();
  for (std::size_t m = 0; m < capture.n_markers(); ++m) s.markers.push_back(summarize_marker(capture, m));
  s.warnings = capture.warnings;
  return s;
}

nlohmann::json to_json(const CaptureSummary& s) {
  nlohmann::json markers = nlohmann::json::array();
  for (const MarkerSummary& m : s.markers)
    markers.push_back({{"name", m.name}, {"role", std::string(to_string(m.role))}, {"missing_frames", m.missing_frames},
                       {"gaps", m.gaps}, {"longest_gap_frames", m.longest_gap_frames},
                       {"solved_frames", m.solved_frames}});
  return {{"format", s.format},     {"source", s.source},   {"units", s.units},
          {"up_axis", s.up_axis},   {"rate_hz", s.rate_hz}, {"frames", s.frames},
          {"duration_s", s.duration_s}, {"markers", markers}, {"metadata", s.metadata},
          {"warnings", s.warnings}};
}

std::string to_text(const CaptureSummary& s) {
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  fmt::format_to(it, "{}: {} format, {} Hz, {} frames ({:.3f} s), units {} (read as mm), up axis {}{}\n", s.source,
                 s.format, s.rate_hz, s.frames, s.duration_s, s.units, s.up_axis,
                 s.up_axis == "+z" ? "" : " (turned to +z)");
  for (const auto& [key, value] : s.metadata) fmt::format_to(it, "  {}: {}\n", key, value);
  fmt::format_to(it, "{} markers:\n", s.markers.size());
  std::size_t width = 4;
  for (const MarkerSummary& m : s.markers) width = std::max(width, m.name.size());
  fmt::format_to(it, "  {:<{}}  {:<18}  {:>7}  {:>5}  {:>11}\n", "name", width, "role", "missing", "gaps",
                 "longest gap");
  for (const MarkerSummary& m : s.markers)
    fmt::format_to(it, "  {:<{}}  {:<18}  {:>7}  {:>5}  {:>11}{}\n", m.name, width, to_string(m.role), m.missing_frames,
                   m.gaps, m.longest_gap_frames, m.solved_frames > 0 ? "  solved" : "");
  return std::string(out.data(), out.size());
}

std::optional<TableLayout> guess_unknown_table(const std::filesystem::path& path, const ReadOptions& options) {
  if (options.format || options.layout) return std::nullopt;
  const auto head = read_file_head(path, 64 << 10);
  if (!head || head->empty()) return std::nullopt;
  std::string ext = path.extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  const auto chosen = choose_reader(path.string(), ext, std::string_view(*head).substr(0, 4096), std::nullopt);
  TableLayout layout = guess_layout(*head);
  // A format told by content matched; one told by extension alone (txt) failed: a table with a
  // header line is not dataset text, a headerless one is a damaged dataset file.
  if (chosen && ((*chosen)->sniff || layout.header_line == 0)) return std::nullopt;
  if (layout.markers.empty()) return std::nullopt;
  return layout;
}

}  // namespace papilio::io

namespace papilio::io {
namespace {

std::size_t missing_samples(const CaptureSummary& s) {
  std::size_t n = 0;
  for (const MarkerSummary& m : s.markers) n += m.missing_frames;
  return n;
}

}  // namespace

std::string to_line(const CaptureSummary& s) {
  return fmt::format("{}: {}, {} frames at {:g} Hz ({:.3f} s), {} markers, {} missing samples",
                     s.source.empty() ? "(no source)" : s.source, s.format, s.frames, s.rate_hz, s.duration_s,
                     s.markers.size(), missing_samples(s));
}

std::string to_html(const CaptureSummary& s) {
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  fmt::format_to(it, "<div class=\"papilio-capture\"><p><b>papilio.Capture</b> {}</p>\n", escape_html(to_line(s)));
  fmt::format_to(it, "<table><tr><th>marker</th><th>role</th><th>missing frames</th><th>gaps</th>"
                     "<th>longest gap</th></tr>\n");
  for (const MarkerSummary& m : s.markers)
    fmt::format_to(it, "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", escape_html(m.name),
                   to_string(m.role), m.missing_frames, m.gaps, m.longest_gap_frames);
  fmt::format_to(it, "</table>\n");
  for (const std::string& w : s.warnings) fmt::format_to(it, "<p>warning: {}</p>\n", escape_html(w));
  fmt::format_to(it, "</div>");
  return std::string(out.data(), out.size());
}

}  // namespace papilio::io

#include <papilio/pipeline/inspect.hpp>

#include <fmt/core.h>

namespace papilio::pipeline {
namespace {

// Every line of `lines` indented by two spaces.
std::string indented(const std::string& lines) {
  std::string text;
  for (std::size_t at = 0; at < lines.size();) {
    const std::size_t end = lines.find('\n', at);
    text += "  " + lines.substr(at, end == std::string::npos ? std::string::npos : end - at + 1);
    at = end == std::string::npos ? lines.size() : end + 1;
  }
  return text;
}

std::string mirror_text(const fill::MirrorReport& r) {
  std::string text = "mirror (left wing = right wing reflected through the body plane, to 1e-6 mm):\n";
  text += indented(fill::describe(r));
  return text + (r.is_mirrored ? "  => mirrored flight" : "  => not a mirrored flight") +
         fmt::format(" ({:.0f}% of frames)\n", 100.0 * r.mirrored_share());
}

std::string clean_text(const clean::CleanReport& report) {
  std::string text = "clean (what `papilio process` would change first; --no-clean skips it):\n";
  text += indented(clean::format_report(report, 10));
  for (const std::string& w : report.warnings) text += "  warning: " + w + "\n";
  return text;
}

}  // namespace

Expected<InspectReport> inspect(const Capture& capture) {
  InspectReport report{io::summarize(capture), std::nullopt, {}};
  if (auto mirror = fill::check_mirror(capture)) report.mirror = *mirror;
  Capture copy = capture;  // the preview never changes the capture
  PAPILIO_TRY(report.clean, clean::clean_capture(copy));
  return report;
}

std::string inspect_text(const InspectReport& report) {
  return io::to_text(report.summary) + (report.mirror ? mirror_text(*report.mirror) : "") + clean_text(report.clean);
}

nlohmann::json inspect_json(const InspectReport& report) {
  nlohmann::json json = io::to_json(report.summary);
  json["mirror"] = report.mirror ? fill::mirror_to_json(*report.mirror) : nlohmann::json(nullptr);
  json["clean"] = clean::report_json(report.clean, clean::CleanOptions{});
  return json;
}

}  // namespace papilio::pipeline

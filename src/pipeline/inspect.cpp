#include <papilio/pipeline/inspect.hpp>

#include <fmt/core.h>

namespace papilio::pipeline {
namespace {

std::string mirror_text(const fill::MirrorReport& r) {
  std::string text = "mirror (left wing = right wing reflected through the body plane, to 1e-6 mm):\n";
  std::string lines = fill::describe(r);
  for (std::size_t at = 0; at < lines.size();) {
    const std::size_t end = lines.find('\n', at);
    text += "  " + lines.substr(at, end - at + 1);
    at = end + 1;
  }
  return text + (r.is_mirrored ? "  => mirrored flight" : "  => not a mirrored flight") +
         fmt::format(" ({:.0f}% of frames)\n", 100.0 * r.mirrored_share());
}

}  // namespace

InspectReport inspect(const Capture& capture) {
  InspectReport report{io::summarize(capture), std::nullopt};
  if (auto mirror = fill::check_mirror(capture)) report.mirror = *mirror;
  return report;
}

std::string inspect_text(const InspectReport& report) {
  return io::to_text(report.summary) + (report.mirror ? mirror_text(*report.mirror) : "");
}

nlohmann::json inspect_json(const InspectReport& report) {
  nlohmann::json json = io::to_json(report.summary);
  json["mirror"] = report.mirror ? fill::mirror_to_json(*report.mirror) : nlohmann::json(nullptr);
  return json;
}

}  // namespace papilio::pipeline

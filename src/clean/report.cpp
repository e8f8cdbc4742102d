#include <papilio/clean/clean.hpp>

#include <map>

#include <fmt/format.h>

namespace papilio::clean {

nlohmann::json report_json(const CleanReport& report, const CleanOptions& options) {
  nlohmann::json samples = nlohmann::json::object();
  for (int k = 1; k < k_clean_kind_count; ++k) samples[std::string(to_string(CleanKind(k)))] = report.samples[std::size_t(k)];
  nlohmann::json changes = nlohmann::json::array();
  for (const CleanChange& c : report.changes)
    changes.push_back({{"marker", c.marker}, {"first_frame", c.first_frame}, {"last_frame", c.last_frame},
                       {"frames", c.last_frame - c.first_frame + 1}, {"kind", std::string(to_string(c.kind))},
                       {"detail", c.detail}, {"evidence", c.evidence}});
  const nlohmann::json opts = {{"swaps", options.swaps},
                               {"spikes", options.spikes},
                               {"fragments", options.fragments},
                               {"fragment_names", options.fragment_names},
                               {"axis_step_frames", options.axis_step_frames},
                               {"spike_floor_mm", options.spike_floor_mm},
                               {"spike_threshold", options.spike_threshold},
                               {"distance_floor_mm", options.distance_floor_mm},
                               {"distance_threshold", options.distance_threshold},
                               {"switch_cost", options.switch_cost}};
  return {{"samples_changed", report.samples_changed()}, {"samples", samples},      {"changes", changes},
          {"dropped_markers", report.dropped_markers},    {"warnings", report.warnings}, {"options", opts}};
}

std::string format_report(const CleanReport& report, std::size_t max_changes) {
  std::string out = fmt::format("clean: {} samples changed", report.samples_changed());
  std::string counts;
  for (int k = 1; k < k_clean_kind_count; ++k)
    if (report.samples[std::size_t(k)] > 0)
      counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", report.samples[std::size_t(k)], to_string(CleanKind(k)));
  out += counts.empty() ? "\n" : " (" + counts + ")\n";
  for (std::size_t i = 0; i < report.changes.size() && i < max_changes; ++i) {
    const CleanChange& c = report.changes[i];
    out += fmt::format("  {} frames {}-{}: {}{}{} ({})\n", c.marker, c.first_frame, c.last_frame, to_string(c.kind),
                       c.detail.empty() ? "" : " ", c.detail, c.evidence);
  }
  if (report.changes.size() > max_changes)
    out += fmt::format("  ... and {} more changes (--report FILE lists every one)\n", report.changes.size() - max_changes);
  if (!report.dropped_markers.empty()) {
    out += "  fragments joined whole and removed:";
    for (const std::string& name : report.dropped_markers) out += " '" + name + "'";
    out += "\n";
  }
  return out;
}

}  // namespace papilio::clean

#include <papilio/report/html_report.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

#include <nlohmann/json.hpp>

#include <papilio/core/json_text.hpp>
#include <papilio/report/rig.hpp>

#include "report/butterfly_mesh.hpp"
#include "report/export_common.hpp"

namespace papilio::report {
namespace {

using nlohmann::json;

// Rounded to `step`; NaN stays NaN (nlohmann writes it as null).
double rounded(double v, double step) { return std::isfinite(v) ? std::round(v / step) * step : v; }

json positions_y_up(const Capture& c, std::size_t m) {
  json out = json::array();
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    const Eigen::Vector3d p = to_y_up(c.position(f, m));
    for (int k = 0; k < 3; ++k) out.push_back(rounded(p[k], 1e-3));
  }
  return out;
}

// The estimated errors (mm) of the marker's filled samples that have one: count, median, 68th
// percentile (the calibrated confidence: about 68% of true errors lie below each estimate) and max;
// nulls when none has an estimate.
json error_summary_json(const Capture& c, std::size_t m) {
  std::vector<double> e;
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    if (!is_measured(c.fill(f, m)) && c.fill(f, m) != FillMethod::missing && std::isfinite(c.error_mm(f, m)))
      e.push_back(c.error_mm(f, m));
  if (e.empty()) return {{"n", 0}, {"median_mm", nullptr}, {"p68_mm", nullptr}, {"max_mm", nullptr}};
  std::sort(e.begin(), e.end());
  auto at = [&e](double q) { return rounded(e[std::size_t(std::floor(q * double(e.size() - 1)))], 0.01); };
  return {{"n", e.size()}, {"median_mm", at(0.5)}, {"p68_mm", at(0.68)}, {"max_mm", rounded(e.back(), 0.01)}};
}

json errors_json(const Capture& c, std::size_t m) {
  json out = json::array();
  for (std::size_t f = 0; f < c.n_frames(); ++f) out.push_back(rounded(c.error_mm(f, m), 0.01));
  return out;
}

json marker_json(const Capture& processed, const Capture* raw, std::size_t m) {
  const Marker& marker = processed.marker(m);
  json fill = json::array(), counts = json::array();
  for (std::size_t f = 0; f < processed.n_frames(); ++f) fill.push_back(int(processed.fill(f, m)));
  for (int k = 0; k < k_fill_method_count; ++k) counts.push_back(processed.count_fill(m, FillMethod(k)));
  json out = {{"name", marker.name}, {"role", std::string(to_string(marker.role))},
              {"processed", positions_y_up(processed, m)}, {"fill", fill}, {"fill_counts", counts}, {"raw", nullptr},
              {"error_mm", errors_json(processed, m)}, {"error_summary", error_summary_json(processed, m)}};
  if (raw && raw->n_frames() == processed.n_frames())
    if (auto r = raw->find_name(marker.name)) out["raw"] = positions_y_up(*raw, *r);
  return out;
}

json mesh_json(const detail::Mesh& mesh) {
  json pos = json::array();
  for (const auto& p : mesh.positions_mm)
    for (int k = 0; k < 3; ++k) pos.push_back(rounded(p[k], 1e-4));
  return {{"positions", pos}, {"indices", mesh.indices}};
}

json quats(const Rig& rig, const std::function<Eigen::Quaterniond(const RigPose&)>& pick) {
  json out = json::array();
  for (const RigPose& p : rig.poses) {
    const Eigen::Quaterniond q = pick(p);
    for (double v : {q.x(), q.y(), q.z(), q.w()}) out.push_back(rounded(v, 1e-7));
  }
  return out;
}

json rig_json(const Rig& rig) {
  json thorax = json::array();
  for (const RigPose& p : rig.poses)
    for (int k = 0; k < 3; ++k) thorax.push_back(rounded(p.p_world_thorax_mm[k], 1e-3));
  json wings = json::object(), meshes = {{"body", mesh_json(detail::body_mesh(detail::body_length_mm(rig)))}};
  for (std::size_t w = 0; w < k_wing_count; ++w) {
    wings[wing_name(Wing(w))] = quats(rig, [w](const RigPose& p) { return p.q_body_wing[w]; });
    meshes[wing_name(Wing(w))] = mesh_json(detail::wing_mesh(Wing(w), detail::forewing_span_mm(rig)));
  }
  return {{"rate_hz", rig.rate_hz}, {"n_frames", rig.poses.size()}, {"thorax", thorax},
          {"body_q", quats(rig, [](const RigPose& p) { return p.q_world_body; })}, {"wing_q", wings},
          {"meshes", meshes}, {"forewing_span_mm", detail::forewing_span_mm(rig)},
          {"bridged_samples", rig.bridged_samples}};
}

json figures_json(const ReportData& extras) {
  json out = json::array();
  for (const Figure& f : extras.figures) {
    json panels = json::array();
    for (const PlotPanel& p : f.panels) {
      json series = json::array(), peaks = json::array();
      for (const PlotSeries& s : p.series) series.push_back({{"name", s.name}, {"values", s.values}, {"dashed", s.is_dashed}});
      for (const PlotPeak& k : p.peaks) peaks.push_back({{"x", k.x}, {"y", k.y}, {"label", k.label}});
      panels.push_back({{"title", p.title}, {"x_label", p.x_label}, {"y_label", p.y_label}, {"x", p.x},
                        {"series", series}, {"peaks", peaks}});
    }
    out.push_back({{"id", f.id}, {"title", f.title}, {"panels", panels}, {"note", f.note}});
  }
  return out;
}

std::string title_of(const Capture& c, const ReportData& extras) {
  if (!extras.title.empty()) return extras.title;
  auto source = c.metadata.find("source");
  return "papilio report: " + (source != c.metadata.end() ? source->second : std::string("capture"));
}

}  // namespace

std::string report_json(const Capture& processed, const Capture* raw, const ReportData& extras) {
  json fill_names = json::array();
  for (int k = 0; k < k_fill_method_count; ++k) fill_names.push_back(std::string(to_string(FillMethod(k))));
  json markers = json::array();
  for (std::size_t m = 0; m < processed.n_markers(); ++m) markers.push_back(marker_json(processed, raw, m));
  json warnings = extras.warnings;
  for (const std::string& w : processed.warnings) warnings.push_back(w);
  json doc = {{"format", "papilio-report/1"}, {"title", title_of(processed, extras)},
              {"rate_hz", processed.rate_hz()}, {"n_frames", processed.n_frames()}, {"fill_methods", fill_names},
              {"markers", markers}, {"figures", figures_json(extras)}, {"rig", nullptr},
              {"table2", {{"columns", extras.table2.columns}, {"values", extras.table2.values}, {"note", extras.table2.note}}}};
  if (auto rig = compute_rig(processed)) doc["rig"] = rig_json(*rig);
  else warnings.push_back("no animated butterfly: " + rig.error().message);
  doc["warnings"] = warnings;
  return json_text(doc);
}

}  // namespace papilio::report

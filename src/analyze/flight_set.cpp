#include <papilio/analyze/flight_set.hpp>

#include <cmath>

#include <fmt/core.h>

#include <papilio/analyze/paper_table2.hpp>
#include <papilio/core/json_text.hpp>

namespace papilio::analyze {
namespace {

using Json = nlohmann::ordered_json;

Json number(std::optional<double> v) {
  return (v && std::isfinite(*v)) ? Json(*v) : Json(nullptr);
}

Json range(const std::optional<Range>& r) {
  return r ? Json::array({r->first, r->second}) : Json(nullptr);
}

Json frequencies(const FrequencySet& f) {
  return {{"flapping", number(f.flapping)}, {"undulation", number(f.undulation)},
          {"yaw", number(f.yaw)}, {"pitch", number(f.pitch)}, {"roll", number(f.roll)}};
}

Json spread(const Spread& s) {
  return {{"mean", number(s.mean)}, {"sd", number(s.sd)}, {"n", s.n}};
}

Json wingbeat(const Wingbeat& w) {
  return {{"start_s", w.start_s},
          {"end_s", w.end_s},
          {"period_s", w.period_s},
          {"frequency_hz", w.frequency_hz},
          {"amplitude_deg", w.amplitude_deg},
          {"downstroke_fraction", w.downstroke_fraction},
          {"right_amplitude_deg", w.right_amplitude_deg},
          {"left_amplitude_deg", w.left_amplitude_deg},
          {"stroke_plane_angle_deg", number(w.stroke_plane_angle_deg)},
          {"speed_m_s", w.speed_m_s},
          {"undulation_amplitude_mm", w.undulation_amplitude_mm}};
}

Json paper_comparison(const FlightMetrics& m) {
  const auto paper = m.flight_number ? paper_table2_row(*m.flight_number) : std::nullopt;
  if (!paper) return nullptr;
  const PaperTable2Row ours = table2_row(m);
  const std::pair<const char*, double PaperTable2Row::*> keys[] = {
      {"length_s", &PaperTable2Row::length_s},
      {"flapping_frequency_hz", &PaperTable2Row::flapping_frequency_hz},
      {"flapping_amplitude_deg", &PaperTable2Row::flapping_amplitude_deg},
      {"undulation_frequency_hz", &PaperTable2Row::undulation_frequency_hz},
      {"undulation_amplitude_mm", &PaperTable2Row::undulation_amplitude_mm},
      {"velocity_m_s", &PaperTable2Row::velocity_m_s}};
  Json values, difference;
  for (const auto& [key, member] : keys) {
    values[key] = (*paper).*member;
    difference[key] = number(ours.*member - (*paper).*member);
  }
  return {{"flight", paper->flight}, {"values", values}, {"difference", difference}};
}

Json beyond_paper(const FlightMetrics& m) {
  Json spread_json = Json::object();
  for (const auto& [key, s] : m.wingbeat_spread) spread_json[key] = spread(s);
  Json beats = Json::array();
  for (const Wingbeat& w : m.wingbeats) beats.push_back(wingbeat(w));
  // stroke_plane_angle_deg and the asymmetries are top-level keys (table_columns).
  return {{"right_elevation_mean_deg", number(m.right_elevation_mean_deg)},
          {"left_elevation_mean_deg", number(m.left_elevation_mean_deg)},
          {"wingbeat_spread", spread_json},
          {"wingbeats", beats}};
}

std::string csv_cell(std::optional<double> v) {
  return (v && std::isfinite(*v)) ? fmt::format("{:.6g}", *v) : std::string();
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Ranges as key.min / key.max, frequency sets as key.flapping ... key.roll.
void add_body_columns(std::vector<Column>& c, const FlightMetrics& m) {
  const std::pair<const char*, const std::optional<Range>*> ranges[] = {
      {"pitch_range_deg", &m.pitch_range_deg}, {"yaw_range_deg", &m.yaw_range_deg},
      {"roll_range_deg", &m.roll_range_deg}};
  for (const auto& [key, r] : ranges) {
    c.push_back({std::string(key) + ".min", *r ? std::optional((*r)->first) : std::nullopt});
    c.push_back({std::string(key) + ".max", *r ? std::optional((*r)->second) : std::nullopt});
  }
  const std::pair<const char*, const FrequencySet*> sets[] = {
      {"dominant_frequency_hz", &m.dominant_frequency_hz},
      {"dominant_frequency_refined_hz", &m.dominant_frequency_refined_hz}};
  for (const auto& [key, f] : sets) {
    const std::string k = key;
    c.insert(c.end(), {{k + ".flapping", f->flapping}, {k + ".undulation", f->undulation},
                       {k + ".yaw", f->yaw}, {k + ".pitch", f->pitch}, {k + ".roll", f->roll}});
  }
}

// The spread over wingbeats: the uncertainty of the numbers built from the wingbeats.
void add_wingbeat_columns(std::vector<Column>& c, const FlightMetrics& m) {
  auto beat = [&](const char* key, bool is_sd) -> std::optional<double> {
    const auto it = m.wingbeat_spread.find(key);
    if (it == m.wingbeat_spread.end()) return std::nullopt;
    return is_sd ? it->second.sd : it->second.mean;
  };
  c.insert(c.end(), {{"wingbeats.count", double(m.wingbeats.size())},
                     {"wingbeats.downstroke_fraction", beat("downstroke_fraction", false)},
                     {"wingbeats.downstroke_fraction.sd", beat("downstroke_fraction", true)},
                     {"wingbeats.frequency_hz.sd", beat("frequency_hz", true)},
                     {"wingbeats.amplitude_deg.sd", beat("amplitude_deg", true)},
                     {"wingbeats.stroke_plane_angle_deg.sd", beat("stroke_plane_angle_deg", true)},
                     {"wingbeats.undulation_amplitude_mm.sd", beat("undulation_amplitude_mm", true)}});
}

}  // namespace

std::vector<Column> table_columns(const FlightMetrics& m) {
  std::vector<Column> c = {
      {"length_s", m.length_s},
      {"flapping_frequency_hz", m.flapping_frequency_hz},
      {"flapping_amplitude_deg", m.flapping_amplitude_deg},
      {"undulation_frequency_hz", m.undulation_frequency_hz},
      {"undulation_amplitude_mm", m.undulation_amplitude_mm},
      {"velocity_m_s", m.velocity_m_s},
      {"flapping_frequency_refined_hz", m.flapping_frequency_refined_hz},
      {"flapping_amplitude_refined_deg", m.flapping_amplitude_refined_deg},
      {"undulation_frequency_refined_hz", m.undulation_frequency_refined_hz},
      {"undulation_amplitude_refined_mm", m.undulation_amplitude_refined_mm}};
  add_body_columns(c, m);
  c.insert(c.end(), {{"stroke_plane_angle_deg", m.stroke_plane_angle_deg},
                     {"elevation_asymmetry_deg", m.elevation_asymmetry_deg},
                     {"amplitude_asymmetry_deg", m.amplitude_asymmetry_deg},
                     {"wing_phase_lag_deg", m.wing_phase_lag_deg}});
  add_wingbeat_columns(c, m);
  return c;
}

std::vector<std::pair<std::string, Spread>> summarize(const std::vector<FlightMetrics>& flights) {
  std::vector<std::pair<std::string, Spread>> out;
  if (flights.empty()) return out;
  const std::vector<Column> first = table_columns(flights.front());
  std::vector<std::vector<double>> values(first.size());
  for (const FlightMetrics& m : flights) {
    const std::vector<Column> columns = table_columns(m);
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c].value && std::isfinite(*columns[c].value)) values[c].push_back(*columns[c].value);
  }
  for (std::size_t c = 0; c < first.size(); ++c) out.emplace_back(first[c].key, spread_of(values[c]));
  return out;
}

nlohmann::ordered_json flight_json(const FlightMetrics& m) {
  Json j = {{"file", m.file},
            {"flight_number", m.flight_number ? Json(*m.flight_number) : Json(nullptr)},
            {"n_frames", m.n_frames},
            {"rate_hz", m.rate_hz},
            {"frequency_resolution_hz", m.frequency_resolution_hz}};
  for (const Column& c : table_columns(m))
    if (c.key.find('.') == std::string::npos) j[c.key] = number(c.value);
  j["pitch_range_deg"] = range(m.pitch_range_deg);
  j["yaw_range_deg"] = range(m.yaw_range_deg);
  j["roll_range_deg"] = range(m.roll_range_deg);
  j["dominant_frequency_hz"] = frequencies(m.dominant_frequency_hz);
  j["dominant_frequency_refined_hz"] = frequencies(m.dominant_frequency_refined_hz);
  j["beyond_paper"] = beyond_paper(m);
  j["paper_table2"] = paper_comparison(m);
  j["frames_used"] = m.frames_used;
  j["messages"] = m.messages;
  return j;
}

std::string flights_json(const std::vector<FlightMetrics>& flights) {
  Json list = Json::array();
  for (const FlightMetrics& m : flights) list.push_back(flight_json(m));
  Json summary = Json::object();
  for (const auto& [key, s] : summarize(flights)) summary[key] = spread(s);
  const Json definitions = {
      {"flapping_amplitude_deg",
       "paper-compatible: the time mean of the inter-wing angle 180 - e_R - e_L measured in one fixed "
       "vertical plane perpendicular to the overall flight direction; not a stroke amplitude"},
      {"flapping_amplitude_refined_deg", "mean per-wingbeat peak-to-trough of beta (the stroke amplitude)"},
      {"frequencies", "raw FFT bins (bin width rate / N); *_refined: sub-bin least-squares fit"},
      {"docs", "docs/kinematics.md"}};
  return json_text(Json{{"flights", list}, {"summary", summary}, {"definitions", definitions}}, 2) + "\n";
}

std::string flights_csv(const std::vector<FlightMetrics>& flights) {
  std::string out = "file";
  if (flights.empty()) return out + "\n";
  for (const Column& c : table_columns(flights.front())) {
    out += ',';
    out += c.key;
  }
  out += "\n";
  for (const FlightMetrics& m : flights) {
    out += csv_text(m.file);
    for (const Column& c : table_columns(m)) {
      out += ',';
      out += csv_cell(c.value);
    }
    out += "\n";
  }
  const auto summary = summarize(flights);
  for (const char* row : {"mean", "sd", "n"}) {
    out += row;
    for (const auto& [key, s] : summary) {
      const double v = row[0] == 'm' ? s.mean : row[0] == 's' ? s.sd : double(s.n);
      out += ',';
      out += csv_cell(v);
    }
    out += "\n";
  }
  return out;
}

}  // namespace papilio::analyze

#include <papilio/analyze/paper_table2.hpp>

#include <array>
#include <cmath>
#include <filesystem>

#include <fmt/core.h>

#include <papilio/analyze/flight_set.hpp>

namespace papilio::analyze {
namespace {

// Chen et al., "A Practical Method for Butterfly Motion Capture", MIG 2022, Table 2.
constexpr std::array<PaperTable2Row, 6> k_rows = {{
    {2, 0.49, 10.24, 187.95, 10.15, 3.13, 1.16},
    {5, 0.47, 10.74, 148.28, 10.74, 2.79, 1.13},
    {7, 0.48, 10.35, 151.01, 10.25, 2.79, 1.21},
    {11, 0.63, 11.05, 134.25, 11.05, 2.59, 1.09},
    {12, 0.45, 11.12, 170.77, 11.16, 2.91, 1.41},
    {15, 0.34, 8.72, 133.91, 8.75, 2.73, 1.17},
}};
constexpr PaperTable2Row k_total_mean = {0, 0.48, 10.37, 154.36, 10.35, 2.82, 1.20};
constexpr PaperTable2Row k_total_sd = {0, 0.09, 0.88, 21.30, 0.88, 0.18, 0.11};

using Member = double PaperTable2Row::*;
constexpr Member k_members[] = {&PaperTable2Row::length_s, &PaperTable2Row::flapping_frequency_hz,
                                &PaperTable2Row::flapping_amplitude_deg,
                                &PaperTable2Row::undulation_frequency_hz,
                                &PaperTable2Row::undulation_amplitude_mm, &PaperTable2Row::velocity_m_s};
constexpr int k_decimals[] = {3, 2, 2, 2, 2, 3};
constexpr const char* k_columns[] = {"length_s", "flapping_frequency_hz", "flapping_amplitude_deg",
                                     "undulation_frequency_hz", "undulation_amplitude_mm", "velocity_m_s"};

double value(std::optional<double> v) { return v ? *v : k_nan; }

std::string cell(double v, int decimals, bool is_signed = false) {
  if (!std::isfinite(v)) return fmt::format("{:>14}", "n/r");
  return is_signed ? fmt::format("{:>+14.{}f}", v, decimals) : fmt::format("{:>14.{}f}", v, decimals);
}

std::string row_text(const std::string& label, const PaperTable2Row& r, bool is_signed = false) {
  std::string line = fmt::format("{:<22}", label);
  for (std::size_t c = 0; c < 6; ++c) line += cell(r.*k_members[c], k_decimals[c], is_signed);
  return line + "\n";
}

std::string header() {
  std::string line = fmt::format("{:<22}", "flight");
  for (const char* c : {"length_s", "flap_freq_hz", "flap_amp_deg", "und_freq_hz", "und_amp_mm", "velocity_m_s"})
    line += fmt::format("{:>14}", c);
  return line + "\n";
}

std::string flight_rows(const FlightMetrics& m) {
  std::string label = std::filesystem::path(m.file).filename().string();
  std::string out = row_text(label, table2_row(m));
  PaperTable2Row refined{0, k_nan, value(m.flapping_frequency_refined_hz),
                         value(m.flapping_amplitude_refined_deg), value(m.undulation_frequency_refined_hz),
                         value(m.undulation_amplitude_refined_mm), k_nan};
  out += row_text("  refined", refined);
  const auto paper = m.flight_number ? paper_table2_row(*m.flight_number) : std::nullopt;
  if (!paper) return out;
  PaperTable2Row difference = table2_row(m);
  for (Member member : k_members) difference.*member -= (*paper).*member;
  out += row_text(fmt::format("  paper #{}", paper->flight), *paper);
  out += row_text("  difference", difference, true);
  return out;
}

std::string spread_cell(const std::vector<std::pair<std::string, Spread>>& summary, const char* key,
                        int decimals) {
  for (const auto& [k, s] : summary)
    if (k == key && s.n > 0)
      return fmt::format("{:>14}", fmt::format("{:.{}f}±{:.{}f}", s.mean, decimals, s.sd, decimals));
  return fmt::format("{:>14}", "n/r");
}

std::string summary_rows(const std::vector<FlightMetrics>& flights) {
  const auto summary = summarize(flights);
  std::string line = fmt::format("{:<22}", fmt::format("mean±sd (n={})", flights.size()));
  for (std::size_t c = 0; c < 6; ++c) line += spread_cell(summary, k_columns[c], k_decimals[c]);
  std::string paper = fmt::format("{:<22}", "paper total (18)");
  for (std::size_t c = 0; c < 6; ++c)
    paper += fmt::format("{:>14}", fmt::format("{:.2f}±{:.2f}", k_total_mean.*k_members[c],
                                               k_total_sd.*k_members[c]));
  return line + "\n" + paper + "\n";
}

std::string opt(std::optional<double> v, int decimals) {
  return v ? fmt::format("{:.{}f}", *v, decimals) : std::string("n/r");
}

std::string body_row(const FlightMetrics& m) {
  auto range = [](const std::optional<Range>& r) {
    return r ? fmt::format("{:.1f}..{:.1f}", r->first, r->second) : std::string("n/a");
  };
  const FrequencySet& f = m.dominant_frequency_hz;
  const auto beats = m.wingbeat_spread.find("downstroke_fraction");
  return fmt::format("{:<22}{:>16}{:>18}{:>14}  {}/{}/{}/{}/{}  beats {} downstroke {} stroke_plane {} deg\n",
                     std::filesystem::path(m.file).filename().string(), range(m.pitch_range_deg),
                     range(m.yaw_range_deg), range(m.roll_range_deg), opt(f.flapping, 2),
                     opt(f.undulation, 2), opt(f.yaw, 2), opt(f.pitch, 2), opt(f.roll, 2),
                     m.wingbeats.size(),
                     beats == m.wingbeat_spread.end() ? "n/a" : opt(beats->second.mean, 2),
                     opt(m.stroke_plane_angle_deg, 1));
}

}  // namespace

std::span<const PaperTable2Row> paper_table2() { return k_rows; }
const PaperTable2Row& paper_table2_mean() { return k_total_mean; }
const PaperTable2Row& paper_table2_sd() { return k_total_sd; }

std::optional<PaperTable2Row> paper_table2_row(int flight) {
  for (const PaperTable2Row& r : k_rows)
    if (r.flight == flight) return r;
  return std::nullopt;
}

PaperTable2Row table2_row(const FlightMetrics& m) {
  return {m.flight_number.value_or(0), m.length_s, value(m.flapping_frequency_hz),
          value(m.flapping_amplitude_deg), value(m.undulation_frequency_hz),
          value(m.undulation_amplitude_mm), value(m.velocity_m_s)};
}

std::string format_table2(const std::vector<FlightMetrics>& flights) {
  std::string out = "Table 2 (paper Section 6); flap_amp_deg is the paper-compatible time mean of the "
                    "inter-wing angle, 'refined' gives the stroke amplitude (peak-to-trough)\n";
  out += header();
  for (const FlightMetrics& m : flights) out += flight_rows(m);
  out += summary_rows(flights);
  out += fmt::format("\n{:<22}{:>16}{:>18}{:>14}  {}\n", "flight", "pitch_deg", "yaw_deg", "roll_deg",
                     "dominant Hz flap/und/yaw/pitch/roll");
  for (const FlightMetrics& m : flights) out += body_row(m);
  out += "\nnotes (n/r = not resolvable; definitions in docs/kinematics.md):\n";
  for (const FlightMetrics& m : flights)
    for (const std::string& text : m.messages) out += "  " + text + "\n";
  return out;
}

}  // namespace papilio::analyze

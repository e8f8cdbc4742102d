// The field's figures of a fill benchmark (tune/fill_errors.hpp) as text and JSON: distribution,
// error by gap length, edge jumps, calibration of the estimated error, per flight.
#include <papilio/tune/bench.hpp>

#include <cmath>

#include <fmt/core.h>

namespace papilio::tune {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string cell(double v, int decimals = 2) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : "-"; }

constexpr std::array<std::pair<int, const char*>, 3> k_subsets{{{-1, "all"}, {1, "mirrored"}, {0, "non-mirrored"}}};

nlohmann::json stats_json(const ErrorStats& s) {
  return {{"n", s.n},
          {"n_missing", s.n_missing},
          {"mean_mm", number(s.mean_mm)},
          {"median_mm", number(s.median_mm)},
          {"p95_mm", number(s.p95_mm)},
          {"max_mm", number(s.max_mm)}};
}

nlohmann::json calibration_json(const CalibrationStats& c) {
  return {{"n", c.n},
          {"coverage", number(c.coverage)},
          {"coverage_by_third", {number(c.coverage_by_third[0]), number(c.coverage_by_third[1]), number(c.coverage_by_third[2])}},
          {"spearman", number(c.spearman)}};
}

nlohmann::json bins_json(const std::array<ErrorStats, k_n_length_bins>& bins,
                         const std::array<std::string_view, k_n_length_bins>& names) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t b = 0; b < k_n_length_bins; ++b) {
    nlohmann::json row = stats_json(bins[b]);
    row["bin"] = std::string(names[b]);
    out.push_back(std::move(row));
  }
  return out;
}

std::string stats_cells(const ErrorStats& s) {
  return fmt::format("{:>7} {:>7} {:>7} {:>7} {:>7}", s.n, cell(s.mean_mm), cell(s.median_mm), cell(s.p95_mm),
                     cell(s.max_mm));
}

std::string distribution_table(const BenchResult& r) {
  std::string out = fmt::format("\nleft-wing error over the removed frames (mm):\n{:<9} {:<13} {:>7} {:>7} {:>7} {:>7} {:>7}\n",
                                "method", "flights", "n", "mean", "median", "p95", "max");
  for (const auto& m : r.methods)
    for (const auto& [subset, name] : k_subsets)
      out += fmt::format("{:<9} {:<13} {}\n", subset < 0 ? m.name : "", name,
                         stats_cells(sample_stats(case_records(m, flight_subset(r, subset)), WingFilter::left)));
  return out;
}

std::string bins_table(const BenchResult& r, const char* title, const std::array<std::string_view, k_n_length_bins>& names,
                       bool wingbeats) {
  std::string out = fmt::format("\nby gap length in {} (mean mm / n samples):\n{:<9}", title, "method");
  for (std::string_view name : names) out += fmt::format(" {:>15}", name);
  out += '\n';
  for (const auto& m : r.methods) {
    const auto records = case_records(m, flight_subset(r, -1));
    const auto bins = wingbeats ? stats_by_wingbeats(records, WingFilter::left) : stats_by_frames(records, WingFilter::left);
    out += fmt::format("{:<9}", m.name);
    for (const ErrorStats& s : bins) out += fmt::format(" {:>15}", s.n ? cell(s.mean_mm) + " / " + std::to_string(s.n) : "-");
    out += '\n';
  }
  return out;
}

std::string edge_table(const BenchResult& r) {
  std::string out = fmt::format("\nedge jumps of the filled runs, both wings (mm; second difference across each edge):\n"
                                "{:<9} {:>7} {:>8} {:>8} {:>11} {:>10}\n", "method", "edges", "mean", "max",
                                "truth mean", "truth max");
  for (const auto& m : r.methods) {
    const EdgeStats e = edge_stats(case_records(m, flight_subset(r, -1)), WingFilter::both);
    out += fmt::format("{:<9} {:>7} {:>8} {:>8} {:>11} {:>10}\n", m.name, e.n, cell(e.mean_mm), cell(e.max_mm),
                       cell(e.truth_mean_mm), cell(e.truth_max_mm));
  }
  return out;
}

std::string calibration_table(const BenchResult& r) {
  std::string out = fmt::format("\nestimated error, left wing: share of true errors below it (target ~0.68), by third of "
                                "the estimates, Spearman:\n{:<9} {:<13} {:>7} {:>8} {:>20} {:>9}\n",
                                "method", "flights", "n", "coverage", "thirds", "spearman");
  for (const auto& m : r.methods)
    for (const auto& [subset, name] : k_subsets) {
      const CalibrationStats c = calibration_stats(case_records(m, flight_subset(r, subset)), WingFilter::left);
      if (c.n == 0) continue;
      const std::string thirds = cell(c.coverage_by_third[0]) + " " + cell(c.coverage_by_third[1]) + " " +
                                 cell(c.coverage_by_third[2]);
      out += fmt::format("{:<9} {:<13} {:>7} {:>8} {:>20} {:>9}\n", subset < 0 ? m.name : "", name, c.n,
                         cell(c.coverage), thirds, cell(c.spearman));
    }
  return out;
}

std::string per_flight_figures(const BenchResult& r) {
  std::string out = fmt::format("\nper flight, left wing (mean / median / p95 / max mm):\n{:<24}", "flight");
  for (const auto& m : r.methods) out += fmt::format(" {:>27}", m.name);
  out += '\n';
  for (std::size_t f = 0; f < r.flights.size(); ++f) {
    out += fmt::format("{:<24}", r.flights[f].name);
    for (const auto& m : r.methods) {
      const ErrorStats s = sample_stats(case_records(m, {f}), WingFilter::left);
      out += fmt::format(" {:>27}", cell(s.mean_mm) + " / " + cell(s.median_mm) + " / " + cell(s.p95_mm) + " / " +
                                        cell(s.max_mm));
    }
    out += '\n';
  }
  return out;
}

}  // namespace

std::string format_bench_figures(const BenchResult& r) {
  return distribution_table(r) + bins_table(r, "frames", frame_bin_names(), false) +
         bins_table(r, "wingbeats", wingbeat_bin_names(), true) + edge_table(r) + calibration_table(r) +
         per_flight_figures(r);
}

nlohmann::json bench_figures_json(const MethodScores& m, const BenchResult& r) {
  nlohmann::json distribution = nlohmann::json::object(), calibration = nlohmann::json::object();
  for (const auto& [subset, name] : k_subsets) {
    const auto records = case_records(m, flight_subset(r, subset));
    distribution[name] = stats_json(sample_stats(records, WingFilter::left));
    calibration[name] = calibration_json(calibration_stats(records, WingFilter::left));
  }
  const auto all = case_records(m, flight_subset(r, -1));
  const EdgeStats e = edge_stats(all, WingFilter::both);
  nlohmann::json flights = nlohmann::json::object();
  for (std::size_t f = 0; f < r.flights.size(); ++f) {
    const auto one = case_records(m, {f});
    flights[r.flights[f].name] = {{"distribution", stats_json(sample_stats(one, WingFilter::left))},
                                  {"calibration", calibration_json(calibration_stats(one, WingFilter::left))}};
  }
  return {{"distribution", std::move(distribution)},
          {"by_gap_frames", bins_json(stats_by_frames(all, WingFilter::left), frame_bin_names())},
          {"by_gap_wingbeats", bins_json(stats_by_wingbeats(all, WingFilter::left), wingbeat_bin_names())},
          {"edges", {{"n", e.n}, {"mean_mm", number(e.mean_mm)}, {"max_mm", number(e.max_mm)},
                     {"truth_mean_mm", number(e.truth_mean_mm)}, {"truth_max_mm", number(e.truth_max_mm)}}},
          {"calibration", std::move(calibration)},
          {"flights", std::move(flights)}};
}

}  // namespace papilio::tune

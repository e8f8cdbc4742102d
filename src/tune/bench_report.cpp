// Table, JSON and CSV renderings of a fill benchmark (tune/bench.hpp).
#include <papilio/tune/bench.hpp>

#include <cmath>

#include <fmt/core.h>
#include <fmt/ranges.h>

namespace papilio::tune {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string cell(double v, int decimals = 2) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : "-"; }

nlohmann::json summary_json(const BenchSummary& s) {
  return {{"gap_error_mm", number(s.pooled.gap_error_mm())}, {"gap_error_sd_mm", number(s.gap_error_sd_mm)},
          {"eps_mm", number(s.pooled.eps_mm())},             {"eps_sd_mm", number(s.eps_sd_mm)},
          {"q", number(s.pooled.q())},                       {"removed_frames", s.pooled.gap_frames},
          {"n_flights", s.n_flights}};
}

FlightScore over_seeds(const MethodScores& method, std::size_t flight) {
  FlightScore sum;
  for (const FlightScore& s : method.scores[flight]) sum += s;
  return sum;
}

std::string mirror_cell(const BenchFlightInfo& f) {
  if (!f.is_mirrored) return fmt::format("no ({:.0f}%)", 100.0 * f.mirrored_share);
  return f.mirror_step_m > 0 ? fmt::format("yes, m={} ({:.0f}%)", f.mirror_step_m, 100.0 * f.mirrored_share)
                             : fmt::format("yes ({:.0f}%)", 100.0 * f.mirrored_share);
}

std::string summary_row(const std::string& method, const char* subset, const BenchSummary& s) {
  return fmt::format("{:<9} {:<13} {:>7} {:>8} {:>9} {:>6} {:>8} {:>6} {:>7}\n", method, subset, s.n_flights,
                     s.pooled.gap_frames, cell(s.pooled.gap_error_mm()), cell(s.gap_error_sd_mm),
                     cell(s.pooled.eps_mm()), cell(s.eps_sd_mm), cell(s.pooled.q(), 3));
}

std::string per_flight_table(const BenchResult& r) {
  std::string out = fmt::format("\nper flight, all seeds (gap error mm / eps mm):\n{:<24} {:>6} {:<18}", "flight", "frames", "mirrored");
  for (const auto& m : r.methods) out += fmt::format(" {:>15}", m.name);
  out += '\n';
  for (std::size_t f = 0; f < r.flights.size(); ++f) {
    out += fmt::format("{:<24} {:>6} {:<18}", r.flights[f].name, r.flights[f].n_frames, mirror_cell(r.flights[f]));
    for (const auto& m : r.methods) {
      const FlightScore s = over_seeds(m, f);
      out += fmt::format(" {:>15}", cell(s.gap_error_mm()) + " / " + cell(s.eps_mm()));
    }
    out += '\n';
  }
  return out;
}

}  // namespace

std::string format_bench_table(const BenchResult& r) {
  const std::string seeds = fmt::format("{}", fmt::join(r.seeds, " "));
  const auto mirrored = flight_subset(r, 1), plain = flight_subset(r, 0), all = flight_subset(r, -1);
  std::string out = fmt::format("fill benchmark: {}; seeds {}\nflights: {} ({} mirrored, {} not mirrored)\n\n",
                                r.description, seeds, all.size(), mirrored.size(), plain.size());
  out += fmt::format("{:<9} {:<13} {:>7} {:>8} {:>9} {:>6} {:>8} {:>6} {:>7}\n", "method", "flights", "n", "removed",
                     "gap mm", "sd", "eps mm", "sd", "q 1/mm");
  for (const auto& m : r.methods) {
    out += summary_row(m.name, "all", summarize(m, all));
    out += summary_row("", "mirrored", summarize(m, mirrored));
    out += summary_row("", "non-mirrored", summarize(m, plain));
  }
  return out + per_flight_table(r) + format_bench_figures(r);
}

nlohmann::json bench_to_json(const BenchResult& r) {
  nlohmann::json methods = nlohmann::json::object();
  for (const auto& m : r.methods) {
    nlohmann::json entry = summary_json(summarize(m, flight_subset(r, -1)));
    entry["mirrored"] = summary_json(summarize(m, flight_subset(r, 1)));
    entry["non_mirrored"] = summary_json(summarize(m, flight_subset(r, 0)));
    nlohmann::json flights = nlohmann::json::object();
    for (std::size_t f = 0; f < r.flights.size(); ++f) {
      const FlightScore s = over_seeds(m, f);
      flights[r.flights[f].name] = {{"gap_error_mm", number(s.gap_error_mm())}, {"eps_mm", number(s.eps_mm())},
                                    {"mirrored", r.flights[f].is_mirrored}};
    }
    entry["flights"] = std::move(flights);
    entry["figures"] = bench_figures_json(m, r);
    methods[m.name] = std::move(entry);
  }
  nlohmann::json flights = nlohmann::json::array();
  for (const auto& f : r.flights)
    flights.push_back({{"name", f.name}, {"n_frames", f.n_frames}, {"mirrored", f.is_mirrored},
                       {"mirrored_share", f.mirrored_share}, {"mirror_step_m", f.mirror_step_m},
                       {"period_frames", number(f.period_frames)}});
  return {{"protocol", std::string(to_string(r.protocol))}, {"seeds", r.seeds}, {"methods", std::move(methods)},
          {"flights", std::move(flights)}, {"description", r.description}};
}

std::string bench_to_csv(const BenchResult& r) {
  std::string out = "method,flight,seed,mirrored,n_frames,removed_frames,gap_error_mm,eps_mm,q\n";
  auto row = [&](const std::string& method, const std::string& flight, const std::string& seed, const std::string& mirrored,
                 const FlightScore& s) {
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", method, flight, seed, mirrored, s.n_frames, s.gap_frames,
                       cell(s.gap_error_mm(), 6), cell(s.eps_mm(), 6), cell(s.q(), 6));
  };
  for (const auto& m : r.methods) {
    for (std::size_t f = 0; f < r.flights.size(); ++f)
      for (std::size_t s = 0; s < r.seeds.size(); ++s)
        row(m.name, r.flights[f].name, std::to_string(r.seeds[s]), r.flights[f].is_mirrored ? "yes" : "no", m.scores[f][s]);
    row(m.name, "*pooled*", "all", "all", summarize(m, flight_subset(r, -1)).pooled);
    row(m.name, "*pooled-mirrored*", "all", "yes", summarize(m, flight_subset(r, 1)).pooled);
    row(m.name, "*pooled-non-mirrored*", "all", "no", summarize(m, flight_subset(r, 0)).pooled);
  }
  return out;
}

}  // namespace papilio::tune

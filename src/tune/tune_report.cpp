#include <papilio/tune/tune_report.hpp>

#include <cmath>

#include <fmt/core.h>
#include <fmt/ranges.h>

namespace papilio::tune {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
std::string cell(double v, int decimals = 2) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : "-"; }

nlohmann::json config_json(const TuneConfig& c) {
  return {{"step_m", c.step_m}, {"sg_window", c.window_frames}, {"sg_order", c.order}};
}

nlohmann::json score_json(const FlightScore& s) {
  return {{"eps_mm", number(s.eps_mm())}, {"q", number(s.q())}, {"gap_error_mm", number(s.gap_error_mm())}};
}

nlohmann::json scored_json(const Scored& s) {
  nlohmann::json j = config_json(s.config);
  j.update(score_json(s.score));
  j["rank"] = s.rank;
  return j;
}

std::string scored_line(const char* label, const Scored& s) {
  return fmt::format("  {:<22} {:<24} eps {:>6} mm  q {:>6}  gap error {:>6} mm  rank {}\n", label, to_string(s.config),
                     cell(s.score.eps_mm()), cell(s.score.q(), 4), cell(s.score.gap_error_mm()), s.rank);
}

std::string ga_lines(const SearchOutcome& out) {
  std::string s;
  for (const GaRun& run : out.ga_runs)
    s += scored_line(fmt::format("GA seed {} (gen {})", run.seed, run.result.generation_found).c_str(), run.answer);
  return s;
}

std::string cv_lines(const TuneResult& r, const TuneContext& ctx) {
  if (r.folds.empty()) return "cross-validation: skipped (fewer than two groups)\n";
  std::string s = fmt::format("cross-validation ({}): parameters tuned without the held-out group\n", ctx.cv_scheme);
  for (const CvFold& fold : r.folds)
    s += fmt::format("  {:<22} {:<24} eps {:>6} mm  gap error {:>6} mm\n", fold.group, to_string(fold.chosen),
                     cell(fold.test.eps_mm()), cell(fold.test.gap_error_mm()));
  return s + fmt::format("  {:<22} {:<24} eps {:>6} mm  q {:>6}  gap error {:>6} mm\n", "pooled", "",
                         cell(r.cross_validated.eps_mm()), cell(r.cross_validated.q(), 4),
                         cell(r.cross_validated.gap_error_mm()));
}

}  // namespace

std::string format_tune_text(const TuneResult& r, const TuneOptions& o, const TuneContext& ctx) {
  std::string s = fmt::format("tune: method {}, protocol {}, seeds {}, {} flights, {} configurations, search {}, {:.2f} s\n",
                              o.grid.method,
                              to_string(o.grid.protocol), fmt::join(o.grid.seeds, " "), ctx.flights.size(), r.n_configs,
                              o.search == SearchMethod::ga ? "ga" : "grid", ctx.elapsed_s);
  s += "on all flights:\n";
  s += scored_line("grid optimum", r.all.grid_best);
  s += ga_lines(r.all);
  if (r.paper_default.rank > 0) s += scored_line("paper (8, 19, 13)", r.paper_default);
  s += scored_line("chosen", r.all.chosen);
  return s + cv_lines(r, ctx);
}

nlohmann::json tune_to_json(const TuneResult& r, const TuneOptions& o, const TuneContext& ctx) {
  nlohmann::json ga_runs = nlohmann::json::array();
  for (const GaRun& run : r.all.ga_runs) {
    nlohmann::json j = scored_json(run.answer);
    j["seed"] = run.seed;
    j["generation_found"] = run.result.generation_found;
    j["evaluations"] = run.result.evaluations;
    j["best_q_per_generation"] = run.result.best_q_per_generation;
    ga_runs.push_back(std::move(j));
  }
  nlohmann::json folds = nlohmann::json::array();
  for (const CvFold& fold : r.folds) {
    nlohmann::json flights = nlohmann::json::array();
    for (std::size_t f : fold.test_flights) flights.push_back(ctx.flights[f]);
    nlohmann::json j = {{"group", fold.group}, {"flights", flights}, {"chosen", config_json(fold.chosen)}};
    j.update(score_json(fold.test));
    folds.push_back(std::move(j));
  }
  nlohmann::json cv = {{"scheme", ctx.cv_scheme}, {"folds", folds}};
  cv.update(score_json(r.cross_validated));
  nlohmann::json per_flight = nlohmann::json::object();
  for (std::size_t f = 0; f < ctx.flights.size(); ++f) {
    nlohmann::json j = score_json(r.per_flight_chosen[f]);
    j["group"] = ctx.groups[f];
    per_flight[ctx.flights[f]] = std::move(j);
  }
  return {{"method", o.grid.method},
          {"protocol", std::string(to_string(o.grid.protocol))},
          {"seeds", o.grid.seeds},
          {"search", o.search == SearchMethod::ga ? "ga" : "grid"},
          {"space", {{"step_m", {1, o.grid.space.max_step_m}}, {"sg_window", {o.grid.space.min_window_frames, o.grid.space.max_window_frames}},
                     {"sg_order_max", o.grid.space.max_order}, {"n_configs", r.n_configs}}},
          {"ga_operators", {{"population", o.ga.population}, {"generations", o.ga.generations},
                            {"selection", fmt::format("tournament of {} + {} elite", o.ga.tournament_size, o.ga.elites)},
                            {"crossover", fmt::format("uniform, probability {}", o.ga.crossover_probability)},
                            {"mutation", fmt::format("per-gene redraw, probability {}", o.ga.mutation_probability)}}},
          {"grid_best", scored_json(r.all.grid_best)},
          {"ga_runs", std::move(ga_runs)},
          {"paper_default", r.paper_default.rank > 0 ? scored_json(r.paper_default) : nlohmann::json(nullptr)},
          {"chosen", scored_json(r.all.chosen)},
          {"per_flight", std::move(per_flight)},
          {"cross_validation", std::move(cv)},
          {"elapsed_s", ctx.elapsed_s}};
}

nlohmann::json params_json(const TuneConfig& c, const std::string& method) {
  return {{"method", method}, {"step_m", c.step_m}, {"sg_window", c.window_frames}, {"sg_order", c.order}};
}

}  // namespace papilio::tune

#pragma once
// Renderings of a tuning run (tune/tuner.hpp): the readable summary, JSON, and the parameter file
// that `papilio process --params FILE` reads ({"method", "step_m", "sg_window", "sg_order"}).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/tune/tuner.hpp>

namespace papilio::tune {

// What the tuning was run on, for the reports.
struct TuneContext {
  std::vector<std::string> flights;  // names, in table order
  std::vector<std::string> groups;   // cross-validation group of each flight
  std::string cv_scheme;             // "groups from FILE" or "leave-one-flight-out"
  double elapsed_s = 0.0;            // wall time of the evaluation and search
};

std::string format_tune_text(const TuneResult& result, const TuneOptions& options, const TuneContext& context);
nlohmann::json tune_to_json(const TuneResult& result, const TuneOptions& options, const TuneContext& context);
// {"method": "paper", "step_m": m, "sg_window": n, "sg_order": k} of the chosen configuration.
nlohmann::json params_json(const TuneConfig& config, const std::string& method = "paper");

}  // namespace papilio::tune

#include <papilio/pipeline/tune_run.hpp>

#include <chrono>

#include <papilio/core/atomic_file.hpp>
#include <papilio/pipeline/bench_fill.hpp>
#include <papilio/tune/groups.hpp>

namespace papilio::pipeline {
namespace {

Expected<std::vector<std::string>> groups_for(const std::vector<std::string>& names,
                                              const std::optional<std::filesystem::path>& file) {
  if (!file) return tune::leave_one_out_groups(names);
  PAPILIO_TRY(const std::string text, read_file(*file));
  PAPILIO_TRY(const auto rows, tune::parse_groups(text, file->string()));
  return tune::assign_groups(names, rows, file->string());
}

}  // namespace

Expected<tune::TuneOptions> make_tune_options(const TuneSettings& settings) {
  tune::TuneOptions o;
  const auto protocol = tune::protocol_from_string(settings.protocol);
  if (!protocol)
    return usage_error("--protocol '" + settings.protocol + "' is not a protocol (known: " +
                       std::string(tune::protocol_names()) + ")");
  if (settings.search != "grid" && settings.search != "ga")
    return usage_error("--search must be grid or ga (got '" + settings.search + "')");
  o.grid.protocol = *protocol;
  o.grid.method = settings.method;
  o.grid.seeds = seed_list(settings.first_seed, settings.n_seeds);
  o.grid.n_threads = settings.n_threads;
  o.search = settings.search == "ga" ? tune::SearchMethod::ga : tune::SearchMethod::grid;
  PAPILIO_CHECK(o.validate());
  return o;
}

namespace {

Expected<TuneRun> tune_complete(const std::vector<tune::TruthFlight>& flights,
                                const std::optional<std::filesystem::path>& groups_file,
                                const tune::TuneOptions& options, std::chrono::steady_clock::time_point start) {
  TuneRun run;
  for (const auto& f : flights) run.context.flights.push_back(f.name);
  PAPILIO_TRY(run.context.groups, groups_for(run.context.flights, groups_file));
  run.context.cv_scheme = groups_file ? "groups from " + groups_file->string() : "leave-one-flight-out";
  PAPILIO_TRY(run.result, tune::tune(flights, run.context.groups, options));
  run.context.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace

Expected<TuneRun> tune_flights(std::vector<tune::TruthFlight> flights,
                               const std::optional<std::filesystem::path>& groups_file,
                               const tune::TuneOptions& options, std::vector<std::string>& warnings) {
  const auto start = std::chrono::steady_clock::now();
  PAPILIO_CHECK(options.validate());
  if (flights.empty()) return usage_error("no input flights given");
  PAPILIO_TRY(const auto complete, complete_flights(std::move(flights), warnings));
  return tune_complete(complete, groups_file, options, start);
}

Expected<TuneRun> tune_files(const std::vector<std::filesystem::path>& paths, const io::ReadOptions& read,
                             const std::optional<std::filesystem::path>& groups_file,
                             const tune::TuneOptions& options, std::vector<std::string>& warnings) {
  const auto start = std::chrono::steady_clock::now();
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const auto flights, load_truth_flights(paths, read, warnings));
  return tune_complete(flights, groups_file, options, start);
}

}  // namespace papilio::pipeline

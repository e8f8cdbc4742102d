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

Expected<TuneRun> tune_files(const std::vector<std::filesystem::path>& paths, const io::ReadOptions& read,
                             const std::optional<std::filesystem::path>& groups_file,
                             const tune::TuneOptions& options, std::vector<std::string>& warnings) {
  const auto start = std::chrono::steady_clock::now();
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const auto flights, load_truth_flights(paths, read, warnings));
  TuneRun run;
  for (const auto& f : flights) run.context.flights.push_back(f.name);
  PAPILIO_TRY(run.context.groups, groups_for(run.context.flights, groups_file));
  run.context.cv_scheme = groups_file ? "groups from " + groups_file->string() : "leave-one-flight-out";
  PAPILIO_TRY(run.result, tune::tune(flights, run.context.groups, options));
  run.context.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace papilio::pipeline

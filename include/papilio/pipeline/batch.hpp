#pragma once
// What `papilio batch` runs: every capture of a set of files, folders and globs read, filled,
// smoothed (pipeline::process), measured (analyze) and optionally reported (HTML), in parallel
// over N threads. A bad file is recorded as failed and never stops the others. See docs/batch.md.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/analyze/flight_metrics.hpp>
#include <papilio/analyze/flight_set.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/pipeline/process.hpp>

namespace papilio::pipeline {

struct BatchOptions {
  io::ReadOptions read;
  ProcessOptions process;
  analyze::AnalyzeOptions analyze;
  std::filesystem::path out_dir;                  // created when missing
  std::size_t jobs = 0;                           // threads; 0 = every core
  bool report = false;                            // also STEM.html per flight
  bool force = false;                             // redo files whose outputs are up to date
  std::optional<std::filesystem::path> params;    // its mtime counts for "up to date"
  Status validate() const;                        // usage: empty out_dir, bad read/process/analyze
};

// Expands files, folders (their capture files, recursively, sorted) and globs (* ? [..] in the file
// name part) into a sorted, de-duplicated list. A folder keeps files whose extension names a
// format of io::format_table() (txt tsv csv trc c3d; every CSV format is .csv); `.fill.tsv`
// sidecars and DLTdv `*xyzres.csv` residual files are never inputs. Fails (usage) on a pattern
// that matches nothing or a path that does not exist, naming it.
Expected<std::vector<std::filesystem::path>> expand_inputs(const std::vector<std::string>& patterns);

enum class BatchStatus { ok, skipped, failed };
const char* to_string(BatchStatus status);

struct BatchFileResult {
  std::filesystem::path input;
  std::string stem;                               // output names: OUT/STEM.processed.csv ...
  BatchStatus status = BatchStatus::failed;
  std::string message;                            // the error for failed files
  std::string format;                             // the reader's format name ("motive", ...); "" unread
  std::vector<std::filesystem::path> outputs;
  std::vector<analyze::Column> columns;           // analyze::table_columns (also when skipped)
  nlohmann::ordered_json flight;                  // analyze::flight_json (also when skipped)
  double seconds = 0.0;                           // wall time spent on the file
};

struct BatchProgress {
  std::size_t done = 0, total = 0, failed = 0;
  double elapsed_s = 0.0;
  double rate_files_s() const { return elapsed_s > 0 ? double(done) / elapsed_s : 0.0; }
  double eta_s() const;                           // remaining / rate; 0 when nothing is known
};

// Called (serialised, from a worker thread) after each file.
using BatchProgressFn = std::function<void(const BatchProgress&, const BatchFileResult&)>;

struct BatchResult {
  std::vector<BatchFileResult> files;             // in input order
  std::size_t n_ok = 0, n_skipped = 0, n_failed = 0;
  double elapsed_s = 0.0;
  std::vector<std::filesystem::path> summaries;   // OUT/summary.json, OUT/summary.csv
};

// Per input: OUT/STEM.processed.csv (papilio CSV with the fill record), OUT/STEM.flight.json
// (kinematics) and, with report, OUT/STEM.html; all written atomically. STEM is the input's
// stem made unique (-2, -3, ...). A file whose outputs all exist and are newer than the input
// (and the params file) is skipped unless force; its kinematics are read back from its JSON.
// Then OUT/summary.json and OUT/summary.csv. Fails only on invalid options, no inputs, or an
// output folder / summary that cannot be written; per-file errors are in the result.
Expected<BatchResult> run_batch(const std::vector<std::filesystem::path>& inputs, const BatchOptions& options,
                                const BatchProgressFn& progress = {});

// {"files": [{"input", "status", "message", "format", "outputs", "seconds"}], "flights": [flight_json...],
//  "n_ok", "n_skipped", "n_failed", "failed": [inputs], "parameters": {...}}.
nlohmann::ordered_json batch_summary_json(const BatchResult& result, const BatchOptions& options);
// One row per file: input, status, message, then every kinematics column (empty when failed).
std::string batch_summary_csv(const BatchResult& result);
// A plain-text table: file, status, length s, flapping Hz, amplitude deg, velocity m/s, seconds;
// then the failed files with their messages.
std::string format_batch_table(const BatchResult& result);

}  // namespace papilio::pipeline

#include <papilio/pipeline/batch.hpp>

#include <glob.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include <fmt/core.h>

#include <papilio/core/atomic_file.hpp>
#include <papilio/core/json_text.hpp>
#include <papilio/io/format_registry.hpp>
#include <papilio/report/flight_report.hpp>

#include "pipeline/detail/output_names.hpp"

namespace papilio::pipeline {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

// A file whose extension names a format of io::format_table(), except the files papilio reads
// beside a capture: fill-record sidecars and DLTdv residual files (NAMExyzres.csv).
bool is_capture_file(const fs::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if ((name.size() > 9 && name.ends_with(".fill.tsv")) || name.ends_with("xyzres.csv")) return false;
  std::string ext = path.extension().string();
  if (ext.size() < 2) return false;
  ext = name.substr(name.size() - ext.size() + 1);
  for (const io::FormatEntry& format : io::format_table())
    if (!format.extension.empty() && format.extension == ext) return true;
  return false;
}

bool has_glob_chars(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

// Every path glob(3) matches; empty when none.
std::vector<fs::path> glob_paths(const std::string& pattern) {
  glob_t g{};
  std::vector<fs::path> out;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  return out;
}

// A folder's capture files, recursively; errors (unreadable sub-folders) are skipped.
void add_folder(const fs::path& folder, std::vector<fs::path>& out) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && is_capture_file(it->path())) out.push_back(it->path());
}

Status add_pattern(const std::string& pattern, std::vector<fs::path>& out) {
  std::vector<fs::path> matches;
  if (has_glob_chars(pattern)) matches = glob_paths(pattern);
  else if (std::error_code ec; fs::exists(pattern, ec)) matches.emplace_back(pattern);
  if (matches.empty()) return usage_error(fmt::format("batch: {}: no such file, folder or match", pattern));
  for (const auto& m : matches) {
    std::error_code ec;
    if (fs::is_directory(m, ec)) add_folder(m, out);
    else out.push_back(m);
  }
  return {};
}

std::vector<fs::path> planned_outputs(const fs::path& out_dir, const std::string& stem, bool report) {
  std::vector<fs::path> out = {out_dir / (stem + ".processed.csv"), out_dir / (stem + ".flight.json")};
  if (report) out.push_back(out_dir / (stem + ".html"));
  return out;
}

// True when every output exists and is newer than the input and the params file.
bool up_to_date(const fs::path& input, const std::vector<fs::path>& outputs, const std::optional<fs::path>& params) {
  std::error_code ec;
  auto newest_source = fs::last_write_time(input, ec);
  if (ec) return false;
  if (params) {
    const auto t = fs::last_write_time(*params, ec);
    if (ec) return false;
    newest_source = std::max(newest_source, t);
  }
  for (const auto& out : outputs) {
    const auto t = fs::last_write_time(out, ec);
    if (ec || t <= newest_source) return false;
  }
  return true;
}

nlohmann::ordered_json columns_json(const std::vector<analyze::Column>& columns) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& c : columns) j[c.key] = c.value ? nlohmann::ordered_json(*c.value) : nlohmann::ordered_json();
  return j;
}

// A skipped file's kinematics, read back from its STEM.flight.json.
Status load_previous(const fs::path& json_path, BatchFileResult& file) {
  PAPILIO_TRY(const std::string text, read_file(json_path));
  const auto j = nlohmann::ordered_json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("columns") || !j["columns"].is_object())
    return bad_data(fmt::format("{}: not a papilio flight summary", json_path.string()));
  file.flight = j.value("flight", nlohmann::ordered_json());
  file.format = j.value("format", std::string());
  for (const auto& [key, value] : j["columns"].items())
    file.columns.push_back({key, value.is_number() ? std::optional<double>(value.get<double>()) : std::nullopt});
  return {};
}

Status process_file(const BatchOptions& options, BatchFileResult& file) {
  const auto outputs = planned_outputs(options.out_dir, file.stem, options.report);
  for (const auto& out : outputs) PAPILIO_CHECK(check_not_same_file(file.input, out));
  PAPILIO_TRY(Capture raw, io::read_capture(file.input, options.read));
  file.format = raw.metadata["format"];
  PAPILIO_TRY(ProcessResult processed, process(raw, options.process));
  PAPILIO_TRY(const auto flight, analyze::analyze_flight(processed.capture, file.input.string(), options.analyze));
  file.columns = analyze::table_columns(flight.metrics);
  file.flight = analyze::flight_json(flight.metrics);
  PAPILIO_CHECK(io::write_capture(outputs[0], processed.capture, io::WriteOptions{"csv", {}}));
  nlohmann::ordered_json record = {{"input", file.input.string()}, {"format", file.format}, {"flight", file.flight},
                                   {"columns", columns_json(file.columns)},
                                   {"process", summary_json(processed, options.process)}};
  PAPILIO_CHECK(write_file_atomic(outputs[1], json_text(record, 2) + "\n"));
  if (options.report) {
    PAPILIO_TRY(const auto summary,
                report::write_flight_report(outputs[2], processed.capture, &raw, file.input.string()));
    (void)summary;
  }
  file.outputs = outputs;
  return {};
}

// One file start to end; never throws (an exception becomes a failed file).
void run_one(const BatchOptions& options, BatchFileResult& file) {
  const auto start = Clock::now();
  const auto outputs = planned_outputs(options.out_dir, file.stem, options.report);
  Status status;
  try {
    if (!options.force && up_to_date(file.input, outputs, options.params)) {
      status = load_previous(outputs[1], file);
      if (status) file.status = BatchStatus::skipped, file.outputs = outputs;
    }
    if (file.status != BatchStatus::skipped) {
      file.columns.clear();
      status = process_file(options, file);
      if (status) file.status = BatchStatus::ok;
    }
  } catch (const std::bad_alloc&) {
    status = io_error(fmt::format("{}: out of memory", file.input.string()));
  } catch (const std::exception& e) {
    status = bad_data(fmt::format("{}: internal error: {}", file.input.string(), e.what()));
  }
  if (!status) {
    file.status = BatchStatus::failed;
    file.columns.clear();
    file.message = status.error().message;  // every message names the file
    if (file.message.find(file.input.string()) == std::string::npos)
      file.message = file.input.string() + ": " + file.message;
  }
  file.seconds = std::chrono::duration<double>(Clock::now() - start).count();
}

std::size_t thread_count(std::size_t jobs, std::size_t n_files) {
  std::size_t n = jobs ? jobs : std::max(1u, std::thread::hardware_concurrency());
  return std::max<std::size_t>(1, std::min(n, n_files));
}

void run_all(const BatchOptions& options, BatchResult& result, const BatchProgressFn& progress) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  BatchProgress state{0, result.files.size(), 0, 0.0};
  const auto start = Clock::now();
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < result.files.size();) {
      run_one(options, result.files[i]);
      const std::lock_guard lock(mutex);
      ++state.done;
      if (result.files[i].status == BatchStatus::failed) ++state.failed;
      state.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
      if (progress) progress(state, result.files[i]);
    }
  };
  std::vector<std::thread> threads;
  const std::size_t n_threads = thread_count(options.jobs, result.files.size());
  for (std::size_t t = 1; t < n_threads; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  result.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
}

Status write_summaries(const BatchOptions& options, BatchResult& result) {
  const fs::path json_path = options.out_dir / "summary.json";
  const fs::path csv_path = options.out_dir / "summary.csv";
  PAPILIO_CHECK(write_file_atomic(json_path, json_text(batch_summary_json(result, options), 2) + "\n"));
  PAPILIO_CHECK(write_file_atomic(csv_path, batch_summary_csv(result)));
  result.summaries = {json_path, csv_path};
  return {};
}

}  // namespace

const char* to_string(BatchStatus status) {
  switch (status) {
    case BatchStatus::ok: return "ok";
    case BatchStatus::skipped: return "skipped";
    case BatchStatus::failed: return "failed";
  }
  return "failed";
}

double BatchProgress::eta_s() const {
  const double rate = rate_files_s();
  return rate > 0 && total > done ? double(total - done) / rate : 0.0;
}

Status BatchOptions::validate() const {
  if (out_dir.empty()) return usage_error("batch: -o OUTDIR is required");
  PAPILIO_CHECK(read.validate());
  PAPILIO_CHECK(process.validate());
  PAPILIO_CHECK(analyze.validate());
  return {};
}

Expected<std::vector<fs::path>> expand_inputs(const std::vector<std::string>& patterns) {
  std::vector<fs::path> out;
  for (const auto& p : patterns) PAPILIO_CHECK(add_pattern(p, out));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Expected<BatchResult> run_batch(const std::vector<fs::path>& inputs, const BatchOptions& options,
                                const BatchProgressFn& progress) {
  PAPILIO_CHECK(options.validate());
  if (inputs.empty()) return usage_error("batch: no input files");
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (!fs::is_directory(options.out_dir, ec))
    return io_error(fmt::format("{}: cannot create the output folder", options.out_dir.string()));
  BatchResult result;
  const auto stems = detail::unique_stems(inputs);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    BatchFileResult file;
    file.input = inputs[i];
    file.stem = stems[i];
    result.files.push_back(std::move(file));
  }
  run_all(options, result, progress);
  for (const auto& f : result.files) {
    result.n_ok += f.status == BatchStatus::ok;
    result.n_skipped += f.status == BatchStatus::skipped;
    result.n_failed += f.status == BatchStatus::failed;
  }
  PAPILIO_CHECK(write_summaries(options, result));
  return result;
}

}  // namespace papilio::pipeline

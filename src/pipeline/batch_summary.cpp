// The summaries of a batch run: summary.json, summary.csv and the plain-text table.
#include <papilio/pipeline/batch.hpp>

#include <sstream>

#include <fmt/core.h>

namespace papilio::pipeline {
namespace {

std::optional<double> column(const BatchFileResult& file, const std::string& key) {
  for (const auto& c : file.columns)
    if (c.key == key) return c.value;
  return std::nullopt;
}

std::string cell(std::optional<double> value, int decimals) {
  return value ? fmt::format("{:.{}f}", *value, decimals) : "-";
}

// CSV quoting: fields with a comma, quote or newline are quoted, quotes doubled.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The kinematics columns: those of the first file that has any.
std::vector<std::string> column_keys(const BatchResult& result) {
  for (const auto& f : result.files)
    if (!f.columns.empty()) {
      std::vector<std::string> keys;
      for (const auto& c : f.columns) keys.push_back(c.key);
      return keys;
    }
  return {};
}

}  // namespace

nlohmann::ordered_json batch_summary_json(const BatchResult& result, const BatchOptions& options) {
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  nlohmann::ordered_json flights = nlohmann::ordered_json::array();
  nlohmann::ordered_json failed = nlohmann::ordered_json::array();
  for (const auto& f : result.files) {
    nlohmann::ordered_json outputs = nlohmann::ordered_json::array();
    for (const auto& o : f.outputs) outputs.push_back(o.string());
    files.push_back({{"input", f.input.string()}, {"status", to_string(f.status)}, {"message", f.message},
                     {"format", f.format}, {"outputs", outputs}, {"seconds", f.seconds}});
    if (f.status == BatchStatus::failed) failed.push_back(f.input.string());
    else if (!f.flight.is_null()) flights.push_back(f.flight);
  }
  nlohmann::ordered_json parameters = parameters_json(options.process);  // in its own order
  parameters["report"] = options.report;
  return {{"parameters", parameters}, {"n_files", result.files.size()}, {"n_ok", result.n_ok},
          {"n_skipped", result.n_skipped}, {"n_failed", result.n_failed}, {"elapsed_s", result.elapsed_s},
          {"failed", failed}, {"files", files}, {"flights", flights}};
}

std::string batch_summary_csv(const BatchResult& result) {
  const auto keys = column_keys(result);
  std::ostringstream out;
  out << "file,status,message";
  for (const auto& k : keys) out << ',' << k;
  out << '\n';
  for (const auto& f : result.files) {
    out << csv_field(f.input.string()) << ',' << to_string(f.status) << ',' << csv_field(f.message);
    for (const auto& k : keys) {
      const auto v = column(f, k);
      out << ',';
      if (v) out << fmt::format("{:.17g}", *v);
    }
    out << '\n';
  }
  return out.str();
}

std::string format_batch_table(const BatchResult& result) {
  std::string out = fmt::format("{:<28} {:<8} {:>8} {:>10} {:>10} {:>10} {:>8}\n", "file", "status", "length_s",
                                "flap_hz", "ampl_deg", "speed_m_s", "seconds");
  for (const auto& f : result.files)
    out += fmt::format("{:<28} {:<8} {:>8} {:>10} {:>10} {:>10} {:>8.2f}\n", f.input.filename().string(),
                       to_string(f.status), cell(column(f, "length_s"), 3),
                       cell(column(f, "flapping_frequency_hz"), 2), cell(column(f, "flapping_amplitude_deg"), 1),
                       cell(column(f, "velocity_m_s"), 3), f.seconds);
  out += fmt::format("{} files: {} ok, {} skipped (up to date), {} failed in {:.2f} s\n", result.files.size(),
                     result.n_ok, result.n_skipped, result.n_failed, result.elapsed_s);
  for (const auto& f : result.files)
    if (f.status == BatchStatus::failed) out += fmt::format("failed: {}\n", f.message);
  return out;
}

}  // namespace papilio::pipeline

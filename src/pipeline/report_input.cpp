#include <papilio/pipeline/report_input.hpp>


namespace papilio::pipeline {

Expected<ReportCaptures> prepare_report_captures(Capture input, std::optional<Capture> raw, bool process,
                                                 const ProcessOptions& process_options,
                                                 std::vector<std::string>& notes) {
  ReportCaptures out;
  out.raw = std::move(raw);
  if (!process) {
    out.processed = std::move(input);
    return out;
  }
  if (!out.raw) out.raw = input;
  PAPILIO_TRY(ProcessResult result, pipeline::process(std::move(input), process_options));
  notes.insert(notes.end(), result.notes.begin(), result.notes.end());
  out.processed = std::move(result.capture);
  return out;
}

Expected<ReportCaptures> load_report_captures(const std::filesystem::path& input,
                                              const std::optional<std::filesystem::path>& raw_path,
                                              const io::ReadOptions& read, bool process,
                                              const ProcessOptions& process_options,
                                              std::vector<std::string>& warnings) {
  PAPILIO_TRY(Capture capture, io::read_capture(input, read));
  warnings.insert(warnings.end(), capture.warnings.begin(), capture.warnings.end());
  std::optional<Capture> raw;
  if (raw_path) {
    PAPILIO_TRY(raw, io::read_capture(*raw_path, read));
  }
  return prepare_report_captures(std::move(capture), std::move(raw), process, process_options, warnings);
}

}  // namespace papilio::pipeline

#include "report_input.hpp"

namespace papilio::cli {

void add_report_input(CLI::App* sub, ReportInput& options, bool with_raw) {
  sub->add_option("input", options.input, "capture file (txt, tsv, csv, trc, c3d, ...)")->required();
  sub->add_flag("--process", options.process,
                "fill and smooth IN first (the paper's defaults, as `papilio process`); IN is then the raw capture");
  if (with_raw)
    sub->add_option("--raw", options.raw_path, "the capture before the fill, drawn against IN")->type_name("RAW");
  add_clean_options(sub, options.clean, true);
  add_input_options(sub, options.input_options);
}

Expected<pipeline::ReportCaptures> load_report_input(const ReportInput& options) {
  PAPILIO_TRY(const io::ReadOptions read, to_read_options(options.input_options));
  std::optional<std::filesystem::path> raw;
  if (options.raw_path) raw = *options.raw_path;
  pipeline::ProcessOptions process_options;
  process_options.clean = to_clean_options(options.clean);
  process_options.clean_enabled = !options.clean.no_clean;
  std::vector<std::string> warnings;
  auto captures = pipeline::load_report_captures(options.input, raw, read, options.process, process_options, warnings);
  print_warnings(warnings);
  return captures;
}

}  // namespace papilio::cli

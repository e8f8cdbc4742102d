#include "report_input.hpp"

#include <papilio/io/capture_io.hpp>
#include <papilio/pipeline/process.hpp>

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

Expected<LoadedCaptures> load_report_input(const ReportInput& options) {
  PAPILIO_TRY(const io::ReadOptions read, to_read_options(options.input_options));
  PAPILIO_TRY(Capture input, io::read_capture(options.input, read));
  print_warnings(input.warnings);
  LoadedCaptures out;
  if (options.raw_path) {
    PAPILIO_TRY(Capture raw, io::read_capture(*options.raw_path, read));
    out.raw = std::move(raw);
  }
  if (!options.process) {
    out.processed = std::move(input);
    return out;
  }
  if (!out.raw) out.raw = input;
  pipeline::ProcessOptions process_options;
  process_options.clean = to_clean_options(options.clean);
  process_options.clean_enabled = !options.clean.no_clean;
  PAPILIO_TRY(pipeline::ProcessResult result, pipeline::process(std::move(input), process_options));
  print_warnings(result.notes);
  out.processed = std::move(result.capture);
  return out;
}

}  // namespace papilio::cli

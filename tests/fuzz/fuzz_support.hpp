#pragma once
// The bodies of the libFuzzer harnesses (tests/fuzz/*_fuzz.cpp), shared with the regression replay
// (tests/unit/io/fuzz_regressions_test.cpp) so a saved crashing input is replayed through exactly
// the code that found it. Contract of both functions: any bytes in, an Expected error or a capture
// out, the error a one-line message starting with the source name; a crash, hang, leak, sanitizer
// report or broken message is the bug being looked for. They never touch the file system.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/io/format_registry.hpp>
#include <papilio/io/inspect.hpp>
#include <papilio/io/roles.hpp>
#include <papilio/io/table_layout.hpp>
#include <papilio/pipeline/process.hpp>

namespace papilio::fuzz {

// Bounds of one `process` input: larger captures are skipped (not an error) so one input stays
// well under libFuzzer's -timeout under ASan; the readers themselves are fuzzed without bounds.
inline constexpr std::size_t k_process_max_frames = 2000;
inline constexpr std::size_t k_process_max_markers = 12;

inline std::string_view as_bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// What the reader's output feeds downstream without a file: inspect's summary (text and JSON) and
// the same format's writer (which may refuse the capture with an error), papilio CSV's for the
// formats papilio only reads. JSON is dumped as the
// CLI dumps it (app/commands/inspect.cpp, process.cpp: bytes that are not UTF-8 become U+FFFD).
inline void exercise_capture(const Capture& capture, const io::FormatEntry& format) {
  const io::CaptureSummary summary = io::summarize(capture);
  (void)io::to_text(summary);
  (void)io::to_json(summary).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  const io::FormatEntry& writer = format.format ? format : *io::find_format("csv");
  if (auto written = writer.format(capture, io::NumberFormat{})) (void)written->size();
}

enum class Outcome {
  accepted,     // a capture (reader) or a processed capture (process)
  rejected,     // an Error whose message is one line starting with the source name
  bad_message,  // an Error breaking that contract (the harness aborts: a finding)
};

inline constexpr std::string_view k_source = "fuzz-input";

inline Outcome rejection(const Error& error) {
  const bool named = error.message.rfind(k_source, 0) == 0;
  return named && error.message.find('\n') == std::string::npos ? Outcome::rejected : Outcome::bad_message;
}

inline io::ParseContext fuzz_context(std::optional<double> rate_hz = std::nullopt) {
  io::ParseContext context;
  context.source = std::string(k_source);
  context.rate_hz = rate_hz;
  return context;
}

// The readers of files that state no rate: fuzzed with --rate 100, else they stop at the header.
inline bool needs_rate(std::string_view format_name) {
  return format_name == "dltdv" || format_name == "anipose" || format_name == "dlc3d";
}

// One reader (a name of io::format_table(): txt, tsv, csv, vicon, motive, dltdv, anipose, dlc3d,
// trc, c3d) on `bytes`: its sniffer on the first 4 KB, its parser and the conversion into
// papilio's frame (io::parse_capture), then exercise_capture on success.
inline Outcome fuzz_reader(std::string_view format_name, std::string_view bytes) {
  const io::FormatEntry* format = io::find_format(format_name);
  if (format == nullptr) return Outcome::bad_message;
  if (format->sniff) (void)format->sniff(bytes.substr(0, 4096));
  const auto rate_hz = needs_rate(format_name) ? std::optional<double>(100.0) : std::nullopt;
  auto capture = io::parse_capture(*format, bytes, fuzz_context(rate_hz));
  if (!capture) return rejection(capture.error());
  exercise_capture(*capture, *format);
  return Outcome::accepted;
}

// The layout reader on `bytes` with the layout guessed from them (what `inspect` prints for an
// unknown table), its JSON written and read back first: the guess, the layout JSON and the reader.
inline Outcome fuzz_layout(std::string_view bytes) {
  const io::TableLayout guess = io::guess_layout(bytes);
  (void)guess.to_json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  auto layout = io::TableLayout::from_json(nlohmann::json::parse(guess.to_json().dump(-1, ' ', false,
                                                                 nlohmann::json::error_handler_t::replace)),
                                           std::string(k_source));
  if (!layout) return rejection(layout.error());
  io::ParseContext context = fuzz_context(100.0);
  context.layout = std::move(*layout);
  auto capture = io::parse_capture(*io::find_format("layout"), bytes, context);
  if (!capture) return rejection(capture.error());
  exercise_capture(*capture, *io::find_format("layout"));
  return Outcome::accepted;
}

// The defaults less the Hankel predictor: its completion runs ~400x slower under this build
// (clang -O1, ASan + UBSan, coverage; a 400-frame capture takes 150 s against 0.4 s in Release),
// past the 10 s a fuzzed input may take. Its inputs are finite matrices built by the fill, not
// the bytes read; tests/unit/fill/hankel_*_test.cpp run it under the sanitized suite.
inline const pipeline::ProcessOptions k_fuzz_process_options = [] {
  pipeline::ProcessOptions options;
  options.fill.hankel = false;
  return options;
}();

// `papilio process` with default options (less the Hankel predictor) on whatever a reader accepts: the reader chosen by
// content as read_capture does for an unknown extension (txt when no sniffer matches), roles
// assigned and guessed, then fill + smooth in memory (nothing is written). Inputs beyond the
// bounds above count as rejected. Errors of process() itself need not name the source (the CLI
// adds it), so only the reader's messages are checked.
inline Outcome fuzz_process(std::string_view bytes) {
  if (bytes.empty()) return Outcome::rejected;
  const std::string_view head = bytes.substr(0, 4096);
  auto chosen = io::choose_reader(std::string(k_source), "", head, std::nullopt);
  const io::FormatEntry* format = chosen ? *chosen : io::find_format("txt");
  auto capture = io::parse_capture(*format, bytes, fuzz_context());
  if (!capture) return rejection(capture.error());
  if (capture->n_frames() > k_process_max_frames || capture->n_markers() > k_process_max_markers)
    return Outcome::rejected;
  if (!io::assign_roles(*capture, io::MarkerMap{}, true)) return Outcome::rejected;
  auto result = pipeline::process(std::move(*capture), k_fuzz_process_options);
  if (!result) return Outcome::rejected;
  (void)pipeline::format_summary(*result);
  const auto json = pipeline::summary_json(*result, k_fuzz_process_options);
  (void)json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  return Outcome::accepted;
}

// What the harness named `harness` (tests/fuzz/<harness>_fuzz.cpp, the folders of
// tests/fuzz/regressions/) does with `bytes`.
inline Outcome fuzz_harness(std::string_view harness, std::string_view bytes) {
  if (harness == "process") return fuzz_process(bytes);
  if (harness == "layout") return fuzz_layout(bytes);
  return fuzz_reader(harness, bytes);
}

// The harness verdict: abort (a libFuzzer finding, the input saved) on a broken error contract.
inline int verdict(Outcome outcome) {
  if (outcome == Outcome::bad_message) __builtin_trap();
  return 0;
}

}  // namespace papilio::fuzz

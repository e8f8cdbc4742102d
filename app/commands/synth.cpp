// papilio synth -o FILE: a synthetic capture and its ground truth beside it (FILE.truth.EXT).
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/core.h>

#include <papilio/core/atomic_file.hpp>
#include <papilio/core/json_text.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/io/format_registry.hpp>
#include <papilio/synth/faults.hpp>
#include <papilio/synth/synth.hpp>

#include "command.hpp"

namespace papilio::cli {
namespace {

namespace fs = std::filesystem;

struct SynthArgs {
  std::string output;
  std::string asymmetry = "mild";
  std::optional<std::string> faults;
  synth::SynthOptions options;
};

// out.txt -> out.truth.txt; out -> out.truth.
fs::path truth_path(const fs::path& output) {
  return output.parent_path() / (output.stem().string() + ".truth" + output.extension().string());
}

// out.txt -> out.faults.json.
fs::path faults_path(const fs::path& output) { return output.parent_path() / (output.stem().string() + ".faults.json"); }

// Five markers do not fit the 9-column txt: say so before generating anything.
Status check_format_holds(const SynthArgs& a) {
  if (a.output == "-") return usage_error("synth: -o needs a file path (the ground truth is written beside it)");
  std::string extension = fs::path(a.output).extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  PAPILIO_TRY(const io::FormatEntry* writer, io::choose_writer(a.output, extension, std::nullopt));
  if (a.faults && a.faults->find("fragments=") != std::string::npos && writer->name == "txt")
    return usage_error(fmt::format("synth: {}: fragments are extra unlabelled markers, which the 9-column txt format "
                                   "cannot hold; write .csv, .tsv or .c3d instead", a.output));
  if (a.options.markers == 5 && writer->name == "txt")
    return usage_error(fmt::format("synth: {}: --markers 5 writes thorax plus dorsal and ventral markers per wing, "
                                   "which the 9-column txt format cannot hold; write .csv or .tsv instead "
                                   "(e.g. -o {})", a.output, fs::path(a.output).replace_extension(".csv").string()));
  return {};
}

Status run_synth(SynthArgs a) {
  PAPILIO_TRY(a.options.asymmetry, synth::asymmetry_from_string(a.asymmetry));
  PAPILIO_CHECK(a.options.validate());
  PAPILIO_CHECK(check_format_holds(a));
  std::optional<synth::FaultOptions> fault_options;
  if (a.faults) {
    synth::FaultOptions base;
    base.seed = a.options.seed;
    PAPILIO_TRY(fault_options, synth::parse_fault_spec(*a.faults, base));
  }
  PAPILIO_TRY(synth::SynthResult result, synth::generate(a.options));
  std::optional<synth::FaultLog> faults;
  if (fault_options) {
    if (a.options.markers != 3) return usage_error("synth: --faults needs --markers 3");
    PAPILIO_TRY(faults, synth::inject_faults(result.observed, *fault_options));
  }
  const fs::path output = a.output, truth = truth_path(output);
  PAPILIO_CHECK(io::write_capture(truth, result.truth));
  if (faults) PAPILIO_CHECK(write_file_atomic(faults_path(output), json_text(synth::to_json(*faults), 2) + "\n"));
  if (Status written = io::write_capture(output, result.observed); !written) {
    std::error_code ignored;
    fs::remove(truth, ignored);  // no truth without its capture
    fs::remove(faults_path(output), ignored);
    return written;
  }
  std::cout << fmt::format("synth: wrote {} and {}: {} frames at {} Hz, {:.1f}% of frames missing a marker, seed {}\n",
                           output.string(), truth.string(), result.observed.n_frames(), a.options.rate_hz,
                           100 * result.missing_fraction, a.options.seed);
  if (faults)
    std::cout << fmt::format("synth: wrote {}: {} swaps, {} spikes, {} fragments injected\n", faults_path(output).string(),
                             faults->swaps.size(), faults->spikes.size(), faults->fragments.size());
  return {};
}

}  // namespace

void add_synth(CLI::App& app, Action& action) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* sub = app.add_subcommand("synth", "Generate a synthetic butterfly capture and its ground truth "
                                              "(FILE.truth.EXT beside it)");
  synth::SynthOptions& o = args->options;
  sub->add_option("-o,--output", args->output, "Capture to write (format by extension)")->required();
  sub->add_option("--seed", o.seed, "Random seed")->capture_default_str();
  sub->add_option("--duration-s", o.duration_s, "Length in seconds")->capture_default_str();
  sub->add_option("--rate", o.rate_hz, "Frame rate in Hz")->capture_default_str();
  sub->add_option("--missing-fraction", o.missing_fraction, "Fraction of frames missing >= 1 marker, 0..0.95")
      ->capture_default_str();
  sub->add_option("--asymmetry", args->asymmetry, "Left/right asymmetry: none (exact mirrors), mild, strong")
      ->check(CLI::IsMember({"none", "mild", "strong"}))
      ->capture_default_str();
  sub->add_option("--markers", o.markers, "3 (thorax, wings) or 5 (dorsal + ventral per wing)")
      ->check(CLI::IsMember({3, 5}))
      ->capture_default_str();
  sub->add_option("--noise-mm", o.noise_mm, "Measurement noise (std. deviation per coordinate, mm)")
      ->capture_default_str();
  sub->add_option("--flap-frequency-hz", o.flap_frequency_hz, "Flapping frequency, used exactly")
      ->capture_default_str();
  sub->add_option("--faults", args->faults,
                  "inject tracker faults, e.g. swaps=2,spikes=0.01,fragments=1 (spikes: the wing rate; the thorax gets "
                  "0.3x); writes FILE.faults.json")
      ->type_name("SPEC");
  on_select(sub, action, [args] { return run_synth(*args); });
}

}  // namespace papilio::cli

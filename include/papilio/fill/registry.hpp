#pragma once
// The fill methods by name, so `--method NAME` works and bench-fill / tune iterate over all of
// them. A method fills a Capture in place: every sample it fills gets its FillMethod (spline,
// symmetry, extrapolated, ...); measured samples are never changed. Adding a method = one entry in
// the table in src/fill/registry.cpp.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/fill/options.hpp>

namespace papilio::fill {

// What a fill had to say beyond the fill record: gaps left missing at the ends, frames it could
// not handle, fallbacks it took. One line each, naming the marker and frames.
struct FillReport {
  std::vector<std::string> notes;
};

// Fills `capture` in place. Fails (bad_data) when a marker it needs is missing in every frame or a
// role it needs is absent.
using FillFunction = Expected<FillReport> (*)(Capture& capture, const FillOptions& options);

struct FillMethodInfo {
  std::string_view name;     // as --method spells it
  std::string_view summary;  // one line for --help and docs
  FillFunction run;
  bool needs_wing_set = true;  // false: fills any capture, roles or not (the spline)
};

// Every fill method, the paper's first.
std::span<const FillMethodInfo> fill_methods();
const FillMethodInfo* find_fill_method(std::string_view name);
// "paper, spline" (for messages and --help).
std::string fill_method_names();

// Validates `options` and runs the chosen method, then notes every marker's samples still missing
// before its first / after its last known frame (left missing without --extrapolate).
Expected<FillReport> run_fill(Capture& capture, const FillOptions& options);

}  // namespace papilio::fill

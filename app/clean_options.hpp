#pragma once
// The clean stage's options as every command that runs it spells them: --no-clean (where the stage
// runs by default), --fragments NAME..., and the checks' switches and thresholds.
#include <CLI/CLI.hpp>

#include <papilio/clean/clean.hpp>

namespace papilio::cli {

struct CleanArgs {
  clean::CleanOptions options;
  bool no_clean = false;
  bool no_swaps = false, no_spikes = false, no_fragments = false;
};

// Adds the options to `sub` (group "Clean"); `with_no_clean` adds --no-clean too.
void add_clean_options(CLI::App* sub, CleanArgs& args, bool with_no_clean);

// The options after parsing (the --no-* switches applied).
clean::CleanOptions to_clean_options(const CleanArgs& args);

}  // namespace papilio::cli

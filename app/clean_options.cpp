#include "clean_options.hpp"

namespace papilio::cli {

void add_clean_options(CLI::App* sub, CleanArgs& args, bool with_no_clean) {
  const char* group = "Clean (swapped labels, spikes, fragments; docs/clean.md)";
  if (with_no_clean)
    sub->add_flag("--no-clean", args.no_clean, "skip the clean stage: the fill sees the capture as read")->group(group);
  sub->add_option("--fragments", args.options.fragment_names,
                  "markers to join into the labelled markers' gaps, besides vendor-unlabelled names (Unlabeled N, *N)")
      ->type_name("NAME...")
      ->group(group);
  sub->add_flag("--no-swaps", args.no_swaps, "do not look for swapped labels")->group(group);
  sub->add_flag("--no-spikes", args.no_spikes, "do not reject spikes")->group(group);
  sub->add_flag("--no-fragments", args.no_fragments, "do not join fragments")->group(group);
  sub->add_option("--spike-floor-mm", args.options.spike_floor_mm,
                  "never reject a sample this close to its local fit (default 4; 1.5x at gap edges)")
      ->type_name("MM")
      ->group(group);
  sub->add_option("--spike-threshold", args.options.spike_threshold,
                  "reject beyond this many local robust scales (default 5)")
      ->type_name("K")
      ->group(group);
}

clean::CleanOptions to_clean_options(const CleanArgs& args) {
  clean::CleanOptions options = args.options;
  options.swaps = !args.no_swaps;
  options.spikes = !args.no_spikes;
  options.fragments = !args.no_fragments;
  return options;
}

}  // namespace papilio::cli

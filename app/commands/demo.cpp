// papilio demo: the main job on the embedded synthetic default (no data needed).
#include <iostream>

#include <papilio/pipeline/demo.hpp>

#include "command.hpp"

namespace papilio::cli {

void add_demo(CLI::App& app, Action& action) {
  auto options = std::make_shared<pipeline::DemoOptions>();
  CLI::App* sub = app.add_subcommand(
      "demo", "Generate a synthetic butterfly capture (~79% of frames missing a marker), fill and smooth it, "
              "and compare with its ground truth");
  sub->add_option("--out-dir", options->out_dir, "Folder for the capture, its truth and the result")
      ->capture_default_str();
  sub->add_option("--seed", options->seed, "Seed of the synthetic capture")->capture_default_str();
  on_select(sub, action, [options]() -> Status {
    PAPILIO_TRY(pipeline::DemoResult result, pipeline::run_demo(*options));
    std::cout << pipeline::format_demo(result);
    return {};
  });
}

}  // namespace papilio::cli

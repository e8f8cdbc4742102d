// papilio export IN -o FLIGHT.glb|.bvh [--fps 24|30|60]: the animated butterfly for Blender,
// Unity and three.js.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include <papilio/core/atomic_file.hpp>
#include <papilio/report/animation_export.hpp>

#include "command.hpp"
#include "report_input.hpp"

namespace papilio::cli {
namespace {

struct ExportArgs {
  ReportInput input;
  std::string output;
  int fps = 0;
  std::size_t step_frames = 8;
};

Status run_export(const ExportArgs& args) {
  PAPILIO_CHECK(check_not_same_file(args.input.input, args.output));
  report::AnimationOptions options;
  options.fps = double(args.fps);
  options.rig.step_frames = args.step_frames;
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const pipeline::ReportCaptures captures, load_report_input(args.input));
  PAPILIO_TRY(const report::AnimationSummary s, report::export_animation(captures.processed, args.output, options));
  if (s.bridged_samples > 0)
    print_warnings({fmt::format("{} missing samples were bridged linearly for the animation", s.bridged_samples)});
  std::cout << fmt::format("export: wrote {} ({} keyframes at {:g} fps, {:.3f} s, {:.0f} kB)\n", args.output, s.n_frames,
                           s.rate_hz, s.duration_s, double(s.bytes) / 1024.0);
  return {};
}

}  // namespace

void add_export(CLI::App& app, Action& action) {
  auto* sub = app.add_subcommand("export", "export the animated butterfly as glTF 2.0 binary (.glb) or BVH "
                                           "(metres / centimetres, +Y up)");
  auto args = std::make_shared<ExportArgs>();
  add_report_input(sub, args->input, false);
  sub->add_option("-o,--output", args->output, "FLIGHT.glb or FLIGHT.bvh")->required()->type_name("FILE");
  sub->add_option("--fps", args->fps, "resample to 24, 30 or 60 fps (low-pass at 0.4 x fps first); "
                                      "default: the capture's rate")
      ->check(CLI::IsMember({24, 30, 60}));
  sub->add_option("--step", args->step_frames, "frames m of the body axis r_t(i+m) - r_t(i)")->capture_default_str();
  on_select(sub, action, [args] { return run_export(*args); });
}

}  // namespace papilio::cli

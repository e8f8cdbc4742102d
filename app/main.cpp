// papilio command line: parse, run one library call per subcommand, map errors to exit codes
// (0 ok, 1 bad data or I/O, 2 bad usage including CLI11 parse errors).
#include <cstdio>
#include <exception>
#include <iostream>
#include <vector>

#include <fmt/core.h>

#include "command.hpp"

namespace {

// Every subcommand, in the order `papilio --help` lists them.
const std::vector<papilio::cli::Registrar> k_commands = {
    papilio::cli::add_demo,
    papilio::cli::add_synth,
    papilio::cli::add_inspect,
    papilio::cli::add_clean,
    papilio::cli::add_process,
    papilio::cli::add_analyze,
    papilio::cli::add_bench_fill,
    papilio::cli::add_tune,
    papilio::cli::add_report,
    papilio::cli::add_export,
    papilio::cli::add_plot,
    papilio::cli::add_batch,
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"papilio: fill, smooth, measure and animate motion captures of flying butterflies"};
  app.set_version_flag("--version", std::string("papilio ") + PAPILIO_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  papilio::cli::Action action;
  for (auto add : k_commands) add(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "papilio: " << e.what() << " (see papilio --help)\n";
    return 2;
  }
  if (!action) return 0;
  try {
    papilio::Status status = action();
    if (!status) {
      std::cerr << "papilio: " << status.error().message << '\n';
      return papilio::exit_code(status.error().code);
    }
  } catch (const std::bad_alloc&) {
    std::cerr << "papilio: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "papilio: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

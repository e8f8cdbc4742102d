#pragma once
// The thin CLI: each subcommand file adds its CLI11 subcommand and sets the action to run when it
// is chosen. Actions call one library function, print, and return a Status; main.cpp maps errors
// to exit codes in one place.
#include <functional>
#include <memory>

#include <CLI/CLI.hpp>

#include <papilio/core/expected.hpp>

namespace papilio::cli {

using Action = std::function<Status()>;

// Registers one subcommand; `action` is assigned the subcommand's work when CLI11 selects it.
using Registrar = void (*)(CLI::App& app, Action& action);

void add_synth(CLI::App& app, Action& action);
void add_process(CLI::App& app, Action& action);
void add_clean(CLI::App& app, Action& action);
void add_demo(CLI::App& app, Action& action);
void add_inspect(CLI::App& app, Action& action);
void add_analyze(CLI::App& app, Action& action);
void add_bench_fill(CLI::App& app, Action& action);
void add_tune(CLI::App& app, Action& action);
void add_report(CLI::App& app, Action& action);
void add_export(CLI::App& app, Action& action);
void add_plot(CLI::App& app, Action& action);
void add_batch(CLI::App& app, Action& action);

// Sets `action` to `work` when `sub` is the chosen subcommand.
inline void on_select(CLI::App* sub, Action& action, Action work) {
  sub->callback([&action, work = std::move(work)] { action = work; });
}

}  // namespace papilio::cli

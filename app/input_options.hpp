#pragma once
// The input options every command that reads a capture shares: --format, --rate, --up-axis,
// --units, --layout, the marker-role flags and --markers-map. One call adds them to a subcommand; to_read_options turns them into
// io::ReadOptions after parsing.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include <papilio/core/expected.hpp>
#include <papilio/io/capture_io.hpp>

namespace papilio::cli {

struct InputOptions {
  std::optional<std::string> format;
  std::optional<double> rate_hz;
  std::optional<std::string> up_axis, units, layout;
  io::MarkerMap roles;                      // from the role flags
  std::optional<std::string> markers_map;   // JSON file; the flags override its entries
  bool no_guess = false;
};

// Adds --format, --rate, --up-axis, --units, --layout, --thorax, --right-wing, --left-wing, --right-wing-dorsal,
// --right-wing-ventral, --left-wing-dorsal, --left-wing-ventral, --markers-map, --no-guess-roles.
// `options` must outlive parsing (keep it in the command's shared state).
void add_input_options(CLI::App* sub, InputOptions& options);

// Reads the markers-map file, merges the flags over it and validates (usage error on a bad rate or
// format; bad_data / io for the map file).
Expected<io::ReadOptions> to_read_options(const InputOptions& options);

// Prints a capture's warnings on stderr, one "papilio: warning: ..." line each.
void print_warnings(const std::vector<std::string>& warnings);

}  // namespace papilio::cli

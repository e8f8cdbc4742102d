#include "input_options.hpp"

#include <array>
#include <iostream>
#include <utility>

namespace papilio::cli {
namespace {

constexpr std::array<std::pair<const char*, Role>, 7> k_role_flags{{
    {"--thorax", Role::thorax},
    {"--right-wing", Role::right_wing},
    {"--left-wing", Role::left_wing},
    {"--right-wing-dorsal", Role::right_wing_dorsal},
    {"--right-wing-ventral", Role::right_wing_ventral},
    {"--left-wing-dorsal", Role::left_wing_dorsal},
    {"--left-wing-ventral", Role::left_wing_ventral},
}};

}  // namespace

void add_input_options(CLI::App* sub, InputOptions& options) {
  sub->add_option("--format", options.format,
                  "input format: txt, tsv, csv, vicon, motive, dltdv, anipose, dlc3d, trc, c3d, layout (default: by "
                  "extension and first line)")
      ->group("Input");
  sub->add_option("--rate", options.rate_hz,
                  "capture rate in Hz, overriding the file's (txt default 500; DLTdv, Anipose, DeepLabCut need it)")
      ->group("Input");
  sub->add_option("--up-axis", options.up_axis,
                  "the file's up axis, turned to papilio's +z: +x, -x, +y, -y, +z, -z (default: the format's; Motive +y)")
      ->type_name("AXIS")
      ->group("Input");
  sub->add_option("--units", options.units, "the file's length unit: mm, cm, m (default: what the file says, else mm)")
      ->type_name("UNIT")
      ->group("Input");
  sub->add_option("--layout", options.layout,
                  "JSON layout of any delimited table (papilio inspect FILE prints a guessed one)")
      ->type_name("FILE")
      ->group("Input");
  for (const auto& [flag, role] : k_role_flags)
    sub->add_option(flag, options.roles.get(role), std::string("marker name with the role ") + std::string(to_string(role)))
        ->type_name("NAME")
        ->group("Marker roles");
  sub->add_option("--markers-map", options.markers_map, "JSON file {\"thorax\": \"T\", \"right_wing\": \"RW\", ...}")
      ->type_name("FILE")
      ->group("Marker roles");
  sub->add_flag("--no-guess-roles", options.no_guess, "do not guess roles from names or geometry")
      ->group("Marker roles");
}

Expected<io::ReadOptions> to_read_options(const InputOptions& options) {
  io::ReadOptions read;
  read.format = options.format;
  read.rate_hz = options.rate_hz;
  read.up_axis = options.up_axis;
  read.units = options.units;
  if (options.layout) read.layout = *options.layout;
  read.guess_roles = !options.no_guess;
  if (options.markers_map) {
    PAPILIO_TRY(read.roles, io::MarkerMap::from_json_file(*options.markers_map));
  }
  read.roles = read.roles.overridden_by(options.roles);
  PAPILIO_CHECK(read.validate());
  return read;
}

void add_number_options(CLI::App* sub, io::NumberFormat& numbers) {
  sub->add_option("--decimals", numbers.decimals,
                  "text outputs: positions and error estimates rounded to N decimals of a mm (0.001 mm, QTM's "
                  "resolution, by default)")
      ->type_name("N")
      ->check(CLI::Range(0, 9))
      ->capture_default_str();
  sub->add_flag("--exact", numbers.exact, "text outputs: every number in its shortest form that reads back bit-identical");
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "papilio: warning: " << w << '\n';
}

}  // namespace papilio::cli

#pragma once
// Reading and writing captures in every supported format. The format is chosen by
// ReadOptions/WriteOptions::format, else by the file extension, else (unknown extension) by the
// file's first line; see docs/formats.md for each format and io/format_registry.hpp for the table.
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/number_format.hpp>

namespace papilio::io {

// Role -> marker name chosen by the user (CLI flags or a JSON map file). A single right_wing /
// left_wing names a merged or single wing marker; the dorsal/ventral pairs name a five-marker set.
struct MarkerMap {
  std::optional<std::string> thorax, right_wing, left_wing, right_wing_dorsal, right_wing_ventral,
      left_wing_dorsal, left_wing_ventral;

  // Reads {"thorax": "T", "right_wing": "RW", ...} (keys are role names, see core/marker.hpp;
  // "right-wing" spellings are accepted too). Fails (bad_data / io) naming the file and the key.
  static Expected<MarkerMap> from_json_file(const std::filesystem::path& path);
  // The same from JSON already parsed (an object of role -> name); `source` prefixes the messages.
  static Expected<MarkerMap> from_json(const nlohmann::json& json, const std::string& source);

  // This map with every role that `top` names taken from `top` (explicit flags over a map file).
  MarkerMap overridden_by(const MarkerMap& top) const;

  bool empty() const;
  // The name given for a role, if any (Role::other -> none).
  const std::optional<std::string>& get(Role role) const;
  std::optional<std::string>& get(Role role);
};

// How to read a capture: the CLI's input options (app/input_options.cpp) and the Python
// bindings fill these fields one to one; every field has a default that reads a file as it says.
struct ReadOptions {
  // A name of io::format_table() ("txt", "tsv", "csv", "vicon", "motive", "dltdv", "anipose",
  // "dlc3d", "trc", "c3d", "layout"); else by extension, then by the first line.
  std::optional<std::string> format;
  std::optional<double> rate_hz;      // Hz; overrides the file's rate (txt default 500; DLTdv,
                                      // Anipose and DeepLabCut files need it)
  MarkerMap roles;                    // explicit roles; unnamed roles are guessed
  bool guess_roles = true;
  // The file's up axis: "+x", "-x", "+y", "-y", "+z" or "-z"; none = the format's own (Motive +y,
  // DeepLabCut 3D -y, a layout's up_axis, else +z). Positions are turned once, on reading, into
  // papilio's right-handed +Z-up frame (io/frame_conversion.hpp).
  std::optional<std::string> up_axis;
  // The file's length unit: "mm", "cm" or "m"; none = what the file states (Motive Length Units,
  // TRC Units, C3D POINT:UNITS, a layout's units), else mm. Given, it wins over the file (warned).
  std::optional<std::string> units;
  // A JSON table layout (io/table_layout.hpp): reads any delimited table (format "layout").
  std::optional<std::filesystem::path> layout;
  // Usage errors: rate not finite and > 0, unknown format, up axis or unit, a format other than
  // "layout" together with a layout.
  Status validate() const;
};

// Reads a capture, in mm with +Z up. Sets metadata["format"], metadata["source"], metadata["units"]
// (the file's unit) and metadata["up_axis"] (the file's up axis); reader warnings and role
// guesses go to Capture::warnings. For formats without an inline fill record (txt, tsv, trc,
// vicon) a sidecar `PATH.fill.tsv` beside the file is loaded when present.
// Fails: io (missing, directory, unreadable), bad_data (content; message names file and line),
// usage (unknown format name, bad rate, unit or axis, a bad layout file, a rate the format needs
// but the file and options lack, a marker map naming an absent marker).
// A marker with a thorax or wing role that is missing in every frame is an error naming it.
Expected<Capture> read_capture(const std::filesystem::path& path, const ReadOptions& options = {});

struct WriteOptions {
  std::optional<std::string> format;  // else by the extension of the path
  NumberFormat numbers;               // text formats and the sidecar: 0.001 mm unless exact
  Status validate() const;
};

// Writes a capture atomically (never half-written). "-" writes to stdout (no sidecar; format
// else txt). Formats without an inline fill record get the sidecar `PATH.fill.tsv` when any sample
// is filled or has an error estimate (a stale sidecar from an earlier write is removed otherwise).
// Fails: usage (unknown format), bad_data (the format cannot hold this capture, e.g. txt needs
// exactly thorax/right_wing/left_wing), io.
Status write_capture(const std::filesystem::path& path, const Capture& capture,
                     const WriteOptions& options = {});

// A capture from positions in frame-major order, [(frame * names.size() + marker) * 3 + axis]
// (mm, NaN missing; a C-ordered frames x markers x 3 array), checked as read_capture checks a
// file: rate finite and > 0 (usage), names unique and coordinates finite and |x| <= 1e9 mm
// (bad_data, naming frame and marker). `roles` holds one role name per marker ("other" allowed)
// or is empty, and then roles are guessed from the names and geometry as read_capture does. A
// sample with only some coordinates NaN becomes wholly missing, with a warning. Empty `names`
// give "marker1", "marker2", ... metadata: source = `source`, format = "array".
Expected<Capture> capture_from_array(std::span<const double> frame_major_mm, std::size_t n_frames,
                                     std::vector<std::string> names, const std::vector<std::string>& roles,
                                     double rate_hz, const std::string& source);

// The sidecar path of a written capture: PATH + ".fill.tsv".
std::filesystem::path fill_sidecar_path(const std::filesystem::path& path);

}  // namespace papilio::io

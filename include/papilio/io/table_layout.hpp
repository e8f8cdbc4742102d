#pragma once
// The description of any delimited table of marker positions (`--layout FILE.json`): delimiter,
// header line, frame or time column, the three columns of each marker, units, up axis and how a
// missing value is spelled. `papilio inspect` on a table no format matches prints a guessed one
// (guess_layout), ready to edit. The JSON keys are the member names; see docs/formats.md.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/core/expected.hpp>
#include <papilio/core/marker.hpp>

namespace papilio::io {

// A column by its header name, or by its 1-based number (`number` > 0 wins; the JSON is a string
// or a number).
struct ColumnRef {
  std::string name;
  std::size_t number = 0;
  std::string describe() const;  // "'T_x'" or "column 3"
};

struct LayoutMarker {
  std::string name;
  ColumnRef x, y, z;
  std::optional<Role> role;  // optional; else roles are guessed as for any capture
};

struct TableLayout {
  std::string delimiter = ",";          // one character ("," ";" "\t" "|" ...) or "whitespace"
  std::size_t header_line = 1;          // 1-based line with the column names; 0 = no header line
  std::size_t first_data_line = 0;      // 1-based; 0 = the line after the header (line 1 without one)
  std::optional<ColumnRef> frame_column;  // frame numbers: a jump keeps rows in their place in time
  std::optional<ColumnRef> time_column;   // seconds: gives the rate when rate_hz and --rate are absent
  std::optional<double> rate_hz;
  std::string units = "mm";             // mm, cm, m
  std::string up_axis = "+z";           // +x -x +y -y +z -z
  std::vector<std::string> missing;     // more spellings of "not seen" ("-9999", "NA"); blank and NaN always are
  std::string comment;                  // lines starting with it are skipped ("" = none)
  std::vector<LayoutMarker> markers;
  std::vector<std::string> notes;       // free text, ignored on reading (the guess explains itself here)

  // Fails (usage, naming `source` and the key) on an unknown key, a wrong type, an unknown unit,
  // axis or role, a delimiter that is not one character or "whitespace", no markers, or a marker
  // without its x, y and z columns.
  static Expected<TableLayout> from_json(const nlohmann::json& json, const std::string& source);
  static Expected<TableLayout> from_json_file(const std::filesystem::path& path);
  nlohmann::ordered_json to_json() const;
  Status validate(const std::string& source) const;
  char delimiter_char() const;          // ' ' for "whitespace"
};

// A layout guessed from the first lines of a table: the delimiter (the one of , \t ; | that splits
// every line alike, else whitespace), the header (the last line before the numbers), a frame and a
// time column by name, and markers from columns named <m>_x <m>_y <m>_z (also <m>.X, "<m> X",
// <m>:x, <m>X) or, without such names, consecutive triples of numeric columns. Units mm and up
// axis +z are placeholders the notes ask to check.
TableLayout guess_layout(std::string_view text);

}  // namespace papilio::io

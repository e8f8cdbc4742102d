#pragma once
// The header of a Motive CSV (io/motive_csv.hpp): the key/value line and the Type, Name, ID,
// Parent, measure and axis rows, found by content, turned into the columns of each marker.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <papilio/core/expected.hpp>

#include "io/detail/csv_cells.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io::detail {

struct MotiveMarkerColumns {
  std::string name;                          // as in the file, or disambiguated
  std::string type;                          // "Marker", "Rigid Body", "Rigid Body Marker", "Bone", ...
  std::string id;
  std::size_t x_column = 0;                  // 0-based; y and z follow
  std::optional<std::size_t> error_column;   // Mean Marker Error (rigid bodies, bones)
  bool is_solved = false;                    // every type but Marker
};

struct MotiveHeader {
  std::vector<std::pair<std::string, std::string>> keys;  // the first line's key/value pairs, in order
  std::vector<MotiveMarkerColumns> markers;
  std::size_t last_column = 0;                             // the last column any marker uses
  std::size_t n_rotation_columns = 0, n_quality_columns = 0;
  std::vector<std::string> ignored;                        // columns not read, for one warning
  bool is_headerless = false;                              // no header rows at all: triples assumed
  // The value of a key of the first line (exact, case-insensitive key), if present and not blank.
  std::optional<std::string> key(std::string_view name) const;
};

// Reads lines from `cursor` up to and including the axis row ("Frame,Time (Seconds),X,Y,Z,...").
// Fails (bad_data naming source and line) when the file ends first (a truncated header), when no
// measure row precedes it, when a Position lacks one of X, Y, Z, or when no column is a position.
// An export without any header rows (its first line is already a row of numbers: Frame, Time,
// values) leaves the cursor there and reads every three columns after Time as one marker's X, Y,
// Z ("Marker 1", ...); a column count that is not 2 + 3k is an error (rotations cannot be told
// from positions without the header).
Expected<MotiveHeader> read_motive_header(LineCursor& cursor, CsvCells& cells, const std::string& source);

}  // namespace papilio::io::detail

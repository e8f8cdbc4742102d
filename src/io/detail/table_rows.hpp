#pragma once
// The rows of a delimited table of positions, once a reader knows its columns: shared by the
// Motive, DLTdv, Anipose, DeepLabCut and layout readers. Each row: an optional frame number
// (a jump keeps the rows' place in time, FramePlacer), an optional time in s, three columns per
// marker, an optional residual column per marker. Blank cells and NaN (any case) are missing.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

#include "io/detail/capture_builder.hpp"
#include "io/detail/csv_cells.hpp"
#include "io/detail/frame_placer.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io::detail {

struct TablePlan {
  std::vector<std::string> names;
  std::vector<std::array<std::size_t, 3>> xyz_columns;       // 0-based, per marker
  std::vector<std::optional<std::size_t>> residual_columns;  // per marker (empty: none at all)
  std::optional<std::size_t> frame_column, time_column;
  std::vector<std::string> missing;  // more cell spellings read as missing ("-9999", "NA")
  std::string comment;               // lines starting with it are skipped ("" none)
  std::size_t last_column() const;   // the last column the plan reads
};

struct TableData {
  CaptureBuilder builder{{}};
  FramePlacer placer;
  std::size_t n_short = 0;  // rows ending before the plan's last column (the rest read as missing)
  bool has_extra_values = false;  // some row holds values beyond the plan's last column
  std::optional<double> first_time_s, last_time_s;
  std::size_t first_number = 0, last_number = 0;  // frame numbers (row numbers without a frame column)
  std::vector<std::tuple<std::size_t, std::size_t, float>> residuals;  // frame, marker, value
  std::size_t n_rows() const { return placer.n_rows(); }
  // (frames spanned) / (time spanned) when the rows are timed, else none.
  std::optional<double> rate_from_time() const;
  // The capture (positions as read, times `scale`), residuals (times `residual_scale`) set.
  Capture finish(double rate_hz, double scale, double residual_scale, const std::string& source);
  // The frame-jump and short/long-row warnings, for the capture.
  void add_warnings(const std::string& source, Capture& capture) const;
};

// Reads every remaining line of `cursor` as a row (blank lines skipped). Fails (bad_data naming
// source, line and column) on a cell that is not a number or a frame number that is not a whole
// number or does not increase; no rows is an error too.
Expected<TableData> read_table_rows(LineCursor& cursor, CsvCells& cells, const TablePlan& plan,
                                    const std::string& source);

}  // namespace papilio::io::detail

#include <papilio/io/pose_tables.hpp>

#include <cmath>

#include <fmt/format.h>

#include <papilio/core/atomic_file.hpp>

#include "io/detail/csv_cells.hpp"
#include "io/detail/pose_columns.hpp"
#include "io/detail/table_rows.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

constexpr std::string_view k_axes[3] = {"_X", "_Y", "_Z"};

// The cells of the header without a last empty one (DLTdv writes "pt1_X,...,pt1_Z,").
std::size_t used_cells(const detail::CsvCells& cells) {
  std::size_t n = cells.size();
  while (n > 0 && cells.at(n - 1).empty()) --n;
  return n;
}

Expected<detail::TablePlan> plan_of(const detail::CsvCells& cells, const std::string& source) {
  detail::TablePlan plan;
  const std::size_t n = used_cells(cells);
  if (n == 0 || n % 3 != 0)
    return bad_data(fmt::format("{}: line 1: expected <point>_X,<point>_Y,<point>_Z per point, found {} columns",
                                source, n));
  for (std::size_t c = 0; c < n; c += 3) {
    const auto base = detail::base_of(cells.at(c), k_axes[0]);
    for (std::size_t k = 0; k < 3; ++k)
      if (!base || detail::base_of(cells.at(c + k), k_axes[k]) != base)
        return bad_data(fmt::format("{}: line 1: column {}: expected '{}{}', found {}", source, c + k + 1,
                                    base.value_or("<point>"), k_axes[k], detail::quote(cells.at(c + k))));
    plan.names.emplace_back(*base);
    plan.xyz_columns.push_back({c, c + 1, c + 2});
  }
  return plan;
}

// The DLT residual of each point per frame (pixels), from xyzres; false (warned) when it does not fit.
bool apply_residuals(std::string_view xyzres, const detail::TablePlan& plan, Capture& capture) {
  detail::LineCursor cursor(detail::strip_bom(xyzres));
  detail::CsvCells cells;
  std::string_view line;
  if (!cursor.next(line)) return false;
  cells.split(line);
  if (used_cells(cells) != plan.names.size()) return false;
  std::vector<std::vector<float>> rows;
  while (cursor.next(line)) {
    cells.split(line);
    if (detail::count_filled(cells.cells()) == 0) continue;
    std::vector<float>& row = rows.emplace_back(plan.names.size(), float(k_nan));
    for (std::size_t m = 0; m < row.size(); ++m) {
      double value = k_nan;
      if (!cells.at(m).empty() && !detail::parse_double(cells.at(m), value)) return false;
      row[m] = float(value);
    }
  }
  if (rows.size() != capture.n_frames()) return false;
  capture.enable_quality();
  for (std::size_t f = 0; f < rows.size(); ++f)
    for (std::size_t m = 0; m < rows[f].size(); ++m)
      if (!capture.is_missing(f, m) && std::isfinite(rows[f][m])) capture.set_quality(f, m, rows[f][m], 0);
  capture.metadata["residual_units"] = "px";
  return true;
}

std::optional<std::filesystem::path> residual_path(const std::optional<std::filesystem::path>& path) {
  if (!path) return std::nullopt;
  const std::string name = path->filename().string();
  const std::string lowered = detail::lower(name);
  if (lowered.size() < 10 || lowered.substr(lowered.size() - 10) != "xyzpts.csv") return std::nullopt;
  return path->parent_path() / (name.substr(0, name.size() - 10) + "xyzres.csv");
}

}  // namespace

bool looks_like_dltdv_csv(std::string_view head) {
  detail::CsvCells cells;
  cells.split(detail::first_line(head));
  const std::size_t n = used_cells(cells);
  if (n == 0 || n % 3 != 0) return false;
  for (std::size_t c = 0; c < n; c += 3) {
    const auto base = detail::base_of(cells.at(c), k_axes[0]);
    if (!base || detail::base_of(cells.at(c + 1), k_axes[1]) != base || detail::base_of(cells.at(c + 2), k_axes[2]) != base)
      return false;
  }
  return true;
}

Expected<Capture> parse_dltdv(std::string_view xyzpts, std::optional<std::string_view> xyzres,
                              const ParseContext& context) {
  detail::CsvCells cells;
  PAPILIO_TRY(detail::LineCursor cursor, detail::first_line_cells(xyzpts, cells, context.source));
  PAPILIO_TRY(const detail::TablePlan plan, plan_of(cells, context.source));
  PAPILIO_TRY(Capture capture, detail::read_point_rows(cursor, plan, context, "DLTdv"));
  if (xyzres && !apply_residuals(*xyzres, plan, capture))
    capture.warnings.push_back(context.source + ": the xyzres residual file beside it does not match its points and "
                                                "frames; residuals not read");
  return capture;
}

Expected<Capture> parse_dltdv_csv(std::string_view text, const ParseContext& context) {
  const auto residuals = residual_path(context.path);
  std::error_code ec;
  if (!residuals || !std::filesystem::is_regular_file(*residuals, ec)) return parse_dltdv(text, std::nullopt, context);
  auto res_text = read_file(*residuals);
  if (!res_text) {
    PAPILIO_TRY(Capture capture, parse_dltdv(text, std::nullopt, context));
    capture.warnings.push_back(res_text.error().message + "; residuals not read");
    return capture;
  }
  PAPILIO_TRY(Capture capture, parse_dltdv(text, std::string_view(*res_text), context));
  if (capture.has_quality()) capture.metadata["dltdv_residual_file"] = residuals->string();
  return capture;
}

}  // namespace papilio::io

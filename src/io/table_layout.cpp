#include <papilio/io/table_layout.hpp>

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include <papilio/core/atomic_file.hpp>
#include <papilio/io/frame_conversion.hpp>

#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

using Json = nlohmann::json;

constexpr std::array<std::string_view, 12> k_keys = {"delimiter", "header_line", "first_data_line", "frame_column",
                                                     "time_column", "rate_hz", "units", "up_axis", "missing",
                                                     "comment", "markers", "notes"};

Error layout_error(const std::string& source, const std::string& what) {
  return usage_error(fmt::format("{}: layout: {}", source, what));
}

Expected<ColumnRef> column_of(const Json& j, const std::string& source, const std::string& what) {
  if (j.is_string() && !j.get<std::string>().empty()) return ColumnRef{j.get<std::string>(), 0};
  if (j.is_number_unsigned() && j.get<std::size_t>() >= 1) return ColumnRef{"", j.get<std::size_t>()};
  return layout_error(source, what + " must be a column name or a column number from 1");
}

Expected<std::string> string_of(const Json& j, const std::string& source, const std::string& what) {
  if (!j.is_string()) return layout_error(source, what + " must be a string");
  return j.get<std::string>();
}

Expected<std::size_t> line_of(const Json& j, const std::string& source, const std::string& what) {
  if (!j.is_number_unsigned()) return layout_error(source, what + " must be a line number (0 or more)");
  return j.get<std::size_t>();
}

Expected<std::vector<std::string>> strings_of(const Json& j, const std::string& source, const std::string& what) {
  std::vector<std::string> out;
  if (j.is_string()) return std::vector<std::string>{j.get<std::string>()};
  if (!j.is_array()) return layout_error(source, what + " must be a list of strings");
  for (const Json& item : j) {
    PAPILIO_TRY(std::string s, string_of(item, source, what + " entries"));
    out.push_back(std::move(s));
  }
  return out;
}

Expected<LayoutMarker> marker_of(const Json& j, std::size_t k, const std::string& source) {
  const std::string what = fmt::format("markers[{}]", k);
  if (!j.is_object() || !j.contains("name") || !j.contains("x") || !j.contains("y") || !j.contains("z"))
    return layout_error(source, what + " must be {\"name\": ..., \"x\": column, \"y\": column, \"z\": column}");
  LayoutMarker m;
  PAPILIO_TRY(m.name, string_of(j["name"], source, what + ".name"));
  PAPILIO_TRY(m.x, column_of(j["x"], source, what + ".x"));
  PAPILIO_TRY(m.y, column_of(j["y"], source, what + ".y"));
  PAPILIO_TRY(m.z, column_of(j["z"], source, what + ".z"));
  for (const auto& [key, value] : j.items())
    if (key != "name" && key != "x" && key != "y" && key != "z" && key != "role")
      return layout_error(source, fmt::format("{}: unknown key '{}' (name, x, y, z, role)", what, key));
  if (!j.contains("role") || j["role"].is_null()) return m;
  PAPILIO_TRY(const std::string role, string_of(j["role"], source, what + ".role"));
  m.role = role_from_string(role);
  if (!m.role) return layout_error(source, fmt::format("{}.role: unknown role '{}'", what, role));
  return m;
}

Status read_markers(const Json& j, const std::string& source, TableLayout& layout) {
  if (!j.is_array()) return layout_error(source, "markers must be a list");
  for (std::size_t k = 0; k < j.size(); ++k) {
    PAPILIO_TRY(LayoutMarker m, marker_of(j[k], k, source));
    layout.markers.push_back(std::move(m));
  }
  return {};
}

template <class T, class U>
Status set(T& out, Expected<U> value) {
  if (!value) return value.error();
  out = std::move(*value);
  return {};
}

Status read_key(const std::string& key, const Json& v, const std::string& source, TableLayout& l) {
  if (v.is_null()) return {};
  if (key == "delimiter") return set(l.delimiter, string_of(v, source, key));
  if (key == "header_line") return set(l.header_line, line_of(v, source, key));
  if (key == "first_data_line") return set(l.first_data_line, line_of(v, source, key));
  if (key == "frame_column") return set(l.frame_column, column_of(v, source, key));
  if (key == "time_column") return set(l.time_column, column_of(v, source, key));
  if (key == "units") return set(l.units, string_of(v, source, key));
  if (key == "up_axis") return set(l.up_axis, string_of(v, source, key));
  if (key == "comment") return set(l.comment, string_of(v, source, key));
  if (key == "missing") return set(l.missing, strings_of(v, source, key));
  if (key == "notes") return set(l.notes, strings_of(v, source, key));
  if (key == "markers") return read_markers(v, source, l);
  if (!v.is_number()) return layout_error(source, "rate_hz must be a number of Hz");  // the last key: rate_hz
  l.rate_hz = v.get<double>();
  return {};
}

Json column_json(const ColumnRef& c) { return c.number > 0 ? Json(c.number) : Json(c.name); }

}  // namespace

std::string ColumnRef::describe() const {
  return number > 0 ? fmt::format("column {}", number) : "'" + name + "'";
}

char TableLayout::delimiter_char() const {
  if (delimiter == "whitespace") return ' ';
  if (delimiter == "\\t" || delimiter == "tab") return '\t';
  return delimiter.size() == 1 ? delimiter[0] : ',';
}

Status TableLayout::validate(const std::string& source) const {
  const bool one_char = delimiter.size() == 1 && delimiter != "\"" && delimiter != "\n" && delimiter != "\r";
  if (!one_char && delimiter != "whitespace" && delimiter != "tab" && delimiter != "\\t")
    return layout_error(source, fmt::format("delimiter '{}' must be one character or \"whitespace\"", delimiter));
  if (!mm_per_unit(units)) return layout_error(source, fmt::format("units '{}' is not mm, cm or m", units));
  if (!up_axis_from_string(up_axis))
    return layout_error(source, fmt::format("up_axis '{}' is not +x, -x, +y, -y, +z or -z", up_axis));
  if (rate_hz && !(*rate_hz > 0 && *rate_hz < 1e12))
    return layout_error(source, fmt::format("rate_hz {} must be a finite number above 0", *rate_hz));
  if (markers.empty()) return layout_error(source, "no markers (give \"markers\": [{\"name\", \"x\", \"y\", \"z\"}])");
  if (first_data_line != 0 && first_data_line <= header_line)
    return layout_error(source, "first_data_line must come after header_line");
  return {};
}

Expected<TableLayout> TableLayout::from_json(const Json& json, const std::string& source) {
  if (!json.is_object()) return layout_error(source, "not a JSON object like {\"delimiter\": \",\", \"markers\": [...]}");
  TableLayout layout;
  for (const auto& [key, value] : json.items()) {
    if (std::find(k_keys.begin(), k_keys.end(), key) == k_keys.end())
      return layout_error(source, fmt::format("unknown key '{}'", key));
    PAPILIO_CHECK(read_key(key, value, source, layout));
  }
  PAPILIO_CHECK(layout.validate(source));
  return layout;
}

Expected<TableLayout> TableLayout::from_json_file(const std::filesystem::path& path) {
  PAPILIO_TRY(const std::string text, read_file(path));
  const Json json = Json::parse(text, nullptr, false);
  if (json.is_discarded()) return usage_error(path.string() + ": layout: not valid JSON");
  return from_json(json, path.string());
}

nlohmann::ordered_json TableLayout::to_json() const {
  nlohmann::ordered_json j;
  if (!notes.empty()) j["notes"] = notes;
  j["delimiter"] = delimiter;
  j["header_line"] = header_line;
  j["first_data_line"] = first_data_line == 0 ? header_line + 1 : first_data_line;
  j["frame_column"] = frame_column ? column_json(*frame_column) : Json(nullptr);
  j["time_column"] = time_column ? column_json(*time_column) : Json(nullptr);
  j["rate_hz"] = rate_hz ? Json(*rate_hz) : Json(nullptr);
  j["units"] = units;
  j["up_axis"] = up_axis;
  j["missing"] = missing;
  if (!comment.empty()) j["comment"] = comment;
  j["markers"] = nlohmann::ordered_json::array();
  for (const LayoutMarker& m : markers) {
    nlohmann::ordered_json mj{{"name", m.name}, {"x", column_json(m.x)}, {"y", column_json(m.y)}, {"z", column_json(m.z)}};
    if (m.role) mj["role"] = std::string(to_string(*m.role));
    j["markers"].push_back(std::move(mj));
  }
  return j;
}

}  // namespace papilio::io

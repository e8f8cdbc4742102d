#include <papilio/tune/groups.hpp>

#include <filesystem>
#include <sstream>

#include <fmt/core.h>

namespace papilio::tune {
namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

}  // namespace

Expected<std::vector<GroupRow>> parse_groups(std::string_view text, const std::string& source) {
  std::vector<GroupRow> rows;
  std::istringstream in{std::string(text)};
  std::size_t line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto w = words(line);
    if (w.empty()) continue;
    if (w.size() != 2)
      return bad_data(fmt::format("{}: line {}: expected 2 columns (flight, group), found {}", source, line_no, w.size()));
    rows.push_back({w[0], w[1]});
  }
  if (rows.empty()) return bad_data(source + ": no groups (expected lines of: flight group)");
  return rows;
}

Expected<std::vector<std::string>> assign_groups(const std::vector<std::string>& flights,
                                                 const std::vector<GroupRow>& rows, const std::string& source) {
  std::vector<std::string> groups;
  for (const std::string& flight : flights) {
    const GroupRow* match = nullptr;
    for (const GroupRow& row : rows) {
      if (row.flight == flight) { match = &row; break; }
      if (!match && file_name(row.flight) == file_name(flight)) match = &row;
    }
    if (!match) return bad_data(fmt::format("{}: no group for flight {}", source, flight));
    groups.push_back(match->group);
  }
  return groups;
}

std::vector<std::string> leave_one_out_groups(const std::vector<std::string>& flights) { return flights; }

}  // namespace papilio::tune

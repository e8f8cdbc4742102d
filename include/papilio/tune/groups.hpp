#pragma once
// Cross-validation groups: which flights are held out together (for the shared flights, one group
// per butterfly). Read from a two-column text file, never built into the code.
#include <string>
#include <string_view>
#include <vector>

#include <papilio/core/expected.hpp>

namespace papilio::tune {

struct GroupRow {
  std::string flight;  // a path or a file name
  std::string group;
};

// Parses "FLIGHT GROUP" lines (whitespace-separated; blank lines and '#' comments ignored). Fails
// (bad_data) naming `source` and the line: "groups.txt: line 3: expected 2 columns, found 1".
Expected<std::vector<GroupRow>> parse_groups(std::string_view text, const std::string& source);

// The group of each flight: a row matches a flight named exactly as given, or by file name
// ("flight01.txt" matches "../data/flight01.txt"); an exact match wins. Fails (bad_data) naming
// `source` and the first flight with no row.
Expected<std::vector<std::string>> assign_groups(const std::vector<std::string>& flights,
                                                 const std::vector<GroupRow>& rows, const std::string& source);

// Leave-one-flight-out: every flight its own group.
std::vector<std::string> leave_one_out_groups(const std::vector<std::string>& flights);

}  // namespace papilio::tune

#pragma once
// The rows of the dataset text format (io/txt_format.hpp), shared by the serial parser of buffers
// and the block-parallel file reader (txt_parallel.hpp): both must accept and refuse exactly the
// same lines, with the same messages.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <papilio/core/expected.hpp>
#include <papilio/core/marker.hpp>

namespace papilio::io::detail {

inline constexpr std::size_t k_txt_columns = 9;
inline constexpr std::array<Role, 3> k_txt_roles{Role::thorax, Role::right_wing, Role::left_wing};

struct TxtHeader {
  std::optional<double> rate_hz;
  std::array<std::string, 3> names{"thorax", "right_wing", "left_wing"};
};

// "# rate_hz: 250" or "# thorax: T" (a trimmed line starting with '#'); other comments are ignored.
void read_txt_comment(std::string_view line, TxtHeader& header);

// Parses the 9 numbers of one data line into `row`; the error names `source` and `line_number`.
// Each field is parsed in place with std::from_chars: '+' allowed, inf refused, -nan as nan.
Status parse_txt_row(std::string_view line, std::size_t line_number, const std::string& source, double* row);

}  // namespace papilio::io::detail

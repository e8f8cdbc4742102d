#pragma once
// What a reader gets besides the bytes of the file (see io/format_registry.hpp).
#include <filesystem>
#include <optional>
#include <string>

#include <papilio/io/frame_conversion.hpp>
#include <papilio/io/table_layout.hpp>

namespace papilio::io {

struct ParseContext {
  std::string source;                          // names the file in messages
  std::optional<double> rate_hz;               // overrides the file's rate (Hz)
  std::optional<std::filesystem::path> path;   // the file itself, for files beside it (DLTdv xyzres);
                                               // none when parsing a buffer
  std::optional<TableLayout> layout;           // --layout: how to read a delimited table
  // Applied by parse_capture after the reader, never by the reader itself (one conversion at the
  // boundary): the file's length unit (overrides the unit the file states) and its up axis
  // (overrides the layout's and the format's default).
  std::optional<std::string> units;
  std::optional<UpAxis> up_axis;
};

}  // namespace papilio::io

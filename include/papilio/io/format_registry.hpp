#pragma once
// The table of capture formats: one row per format (name, extension, first-line sniffer, parser,
// formatter). Adding a format (C3D) is adding one row in src/io/format_registry.cpp.
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/number_format.hpp>

namespace papilio::io {

// Parses a whole file's bytes. `source` names the file in messages; `rate_hz` overrides the
// file's own rate. The parser leaves roles to read_capture (except txt, whose columns fix them).
using ParseFn = Expected<Capture> (*)(std::string_view bytes, const std::string& source,
                                      std::optional<double> rate_hz);
// Reads a file itself, streaming it instead of holding all its bytes (large text captures); same
// contract as ParseFn. nullptr: read_capture reads the bytes and calls parse.
using ReadPathFn = Expected<Capture> (*)(const std::filesystem::path& path, const std::string& source,
                                         std::optional<double> rate_hz);
// Produces a whole file's bytes, numbers as `numbers` says (text formats); fails (bad_data) when
// the format cannot hold the capture.
using FormatFn = Expected<std::string> (*)(const Capture& capture, const NumberFormat& numbers);
// Receives the bytes of an output file in order; a failure (io) stops the writing.
using ChunkSink = std::function<Status(std::string_view bytes)>;
// Writes a file's bytes through `sink` in pieces (same result as FormatFn, in bounded memory).
using WriteFn = Status (*)(const Capture& capture, const ChunkSink& sink, const NumberFormat& numbers);
// True when the start of a file (its first bytes) looks like this format.
using SniffFn = bool (*)(std::string_view head);

struct FormatEntry {
  std::string_view name;       // "txt", "tsv", "csv", "vicon", "trc", "c3d"
  std::string_view extension;  // lower case, without dot; several formats may share one (csv)
  std::string_view title;      // for messages: "papilio CSV (frame,time,<m>_x,...)"
  SniffFn sniff;               // nullptr: never detected by content
  ParseFn parse;
  FormatFn format;
  bool has_inline_fill;        // false: the fill record goes to the PATH.fill.tsv sidecar
  ReadPathFn read_path = nullptr;  // streaming reader, where the format has one
  WriteFn write = nullptr;         // streaming writer; nullptr: format's bytes are written whole
};

std::span<const FormatEntry> format_table();
const FormatEntry* find_format(std::string_view name);

// Picks the reader: an explicit format (a name, or an extension shared by several formats which
// the first line then decides), else the extension, else the content. Fails (usage for an unknown
// name, bad_data naming what was expected when nothing matches).
Expected<const FormatEntry*> choose_reader(const std::string& source, std::string_view extension,
                                           std::string_view head,
                                           const std::optional<std::string>& format);
// Picks the writer: the explicit format, else the first row with the extension.
Expected<const FormatEntry*> choose_writer(const std::string& target, std::string_view extension,
                                           const std::optional<std::string>& format);

}  // namespace papilio::io

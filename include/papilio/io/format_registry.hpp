#pragma once
// The table of capture formats: one row per format (name, extension, first-line sniffer, parser,
// formatter, the vendor's up axis). Adding a format is adding one row in src/io/format_registry.cpp.
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/frame_conversion.hpp>
#include <papilio/io/parse_context.hpp>

namespace papilio::io {

// Parses a whole file's bytes (see ParseContext: the source for messages, the rate override, the
// path for files beside it, the layout). The parser returns the file's own axes, in mm where the
// file states its unit (recording it as metadata["units"]); parse_capture converts the rest. It
// leaves roles to read_capture (except txt, whose columns fix them, and a layout naming them).
using ParseFn = Expected<Capture> (*)(std::string_view bytes, const ParseContext& context);
// Reads a file itself, streaming it instead of holding all its bytes (large text captures); same
// contract as ParseFn. nullptr: read_capture reads the bytes and calls parse.
using ReadPathFn = Expected<Capture> (*)(const std::filesystem::path& path, const ParseContext& context);
// Produces a whole file's bytes; fails (bad_data) when the format cannot hold the capture.
using FormatFn = Expected<std::string> (*)(const Capture& capture);
// Receives the bytes of an output file in order; a failure (io) stops the writing.
using ChunkSink = std::function<Status(std::string_view bytes)>;
// Writes a file's bytes through `sink` in pieces (same result as FormatFn, in bounded memory).
using WriteFn = Status (*)(const Capture& capture, const ChunkSink& sink);
// True when the start of a file (its first bytes) looks like this format.
using SniffFn = bool (*)(std::string_view head);

struct FormatEntry {
  std::string_view name;       // "txt", "tsv", "csv", "vicon", "trc", "c3d", "motive", ...
  std::string_view extension;  // lower case, without dot; several formats may share one (csv); "" none
  std::string_view title;      // for messages: "papilio CSV (frame,time,<m>_x,...)"
  SniffFn sniff;               // nullptr: never detected by content
  ParseFn parse;
  FormatFn format;             // nullptr: papilio reads the format but does not write it
  bool has_inline_fill;        // false: the fill record goes to the PATH.fill.tsv sidecar
  ReadPathFn read_path = nullptr;  // streaming reader, where the format has one
  WriteFn write = nullptr;         // streaming writer; nullptr: format's bytes are written whole
  UpAxis up_axis = UpAxis::pos_z;  // the vendor's up axis when neither --up-axis nor the file says
  bool states_units = true;        // false: the file never says its unit (mm unless --units, warned)
};

std::span<const FormatEntry> format_table();
const FormatEntry* find_format(std::string_view name);

// Picks the reader: an explicit format (a name, or an extension shared by several formats which
// the first line then decides), else the extension, else the content. Fails (usage for an unknown
// name, bad_data naming what was expected when nothing matches).
Expected<const FormatEntry*> choose_reader(const std::string& source, std::string_view extension,
                                           std::string_view head,
                                           const std::optional<std::string>& format);
// Parses `bytes` with `format` and converts the result once into papilio's frame
// (to_papilio_frame). The one entry point for buffers (tests, fuzzers); read_capture uses it too.
Expected<Capture> parse_capture(const FormatEntry& format, std::string_view bytes, const ParseContext& context);

// The conversion at the io boundary, on what a reader returned: lengths into mm (context.units
// over the unit the reader recorded in metadata["units"], with a warning when they differ; a
// format that states no unit is read as mm with a warning unless --units), then the up axis onto
// +Z (context.up_axis, else the reader's metadata["up_axis"], else the format's default; see
// io/frame_conversion.hpp). Records metadata["units"] (the file's unit) and metadata["up_axis"]
// (the file's up axis, now turned to +z). Fails (usage) on an unknown unit name.
Status to_papilio_frame(Capture& capture, const FormatEntry& format, const ParseContext& context);

// Picks the writer: the explicit format, else the first row with the extension; a format papilio
// only reads is a usage error naming the writable ones.
Expected<const FormatEntry*> choose_writer(const std::string& target, std::string_view extension,
                                           const std::optional<std::string>& format);

}  // namespace papilio::io

#include <papilio/io/format_registry.hpp>

#include <array>
#include <span>

#include <fmt/format.h>

#include <papilio/io/c3d.hpp>
#include <papilio/io/layout_reader.hpp>
#include <papilio/io/motive_csv.hpp>
#include <papilio/io/papilio_csv.hpp>
#include <papilio/io/pose_tables.hpp>
#include <papilio/io/qtm_tsv.hpp>
#include <papilio/io/trc_format.hpp>
#include <papilio/io/txt_format.hpp>
#include <papilio/io/vicon_csv.hpp>

#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

// The readers written before ParseContext take (bytes, source, rate): adapted here.
using SimpleParse = Expected<Capture> (*)(std::string_view, const std::string&, std::optional<double>);
template <SimpleParse F>
Expected<Capture> adapt(std::string_view bytes, const ParseContext& context) {
  return F(bytes, context.source, context.rate_hz);
}
Expected<Capture> read_txt_path(const std::filesystem::path& path, const ParseContext& context) {
  return read_txt_file(path, context.source, context.rate_hz);
}

// One row per format. The first row with an extension is that extension's writer; among the rows
// sharing an extension, the first whose sniffer accepts the file's first line reads it.
const std::array<FormatEntry, 11> k_formats{{
    {"txt", "txt", "dataset text (9 columns: thorax, right wing, left wing)", nullptr, &adapt<&parse_txt>, &format_txt,
     false, &read_txt_path, &write_txt},
    {"tsv", "tsv", "Qualisys QTM TSV (NO_OF_FRAMES ... MARKER_NAMES)", &looks_like_qtm_tsv, &adapt<&parse_qtm_tsv>,
     &format_qtm_tsv, false},
    {"csv", "csv", "papilio CSV (first line 'frame,time,<m>_x,<m>_y,<m>_z,<m>_fill,<m>_error_mm,...')",
     &looks_like_papilio_csv, &adapt<&parse_papilio_csv>, &format_papilio_csv, true},
    {"vicon", "csv", "Vicon Nexus CSV (first line 'Trajectories')", &looks_like_vicon_csv, &adapt<&parse_vicon_csv>,
     &format_vicon_csv, false},
    {"motive", "csv", "OptiTrack Motive CSV (first line 'Format Version,1.2x,...' or ',Type,...')",
     &looks_like_motive_csv, &parse_motive_csv, nullptr, false, nullptr, nullptr, UpAxis::pos_y},
    {"dltdv", "csv", "DLTdv xyzpts CSV (first line '<point>_X,<point>_Y,<point>_Z,...')", &looks_like_dltdv_csv,
     &parse_dltdv_csv, nullptr, false, nullptr, nullptr, UpAxis::pos_z, false},
    {"anipose", "csv", "Anipose pose-3d CSV (first line '<part>_x,<part>_y,<part>_z,<part>_error,...,fnum')",
     &looks_like_anipose_csv, &parse_anipose_csv, nullptr, false, nullptr, nullptr, UpAxis::pos_z, false},
    {"dlc3d", "csv", "DeepLabCut 3D CSV (header rows scorer, [individuals,] bodyparts, coords x,y,z)",
     &looks_like_dlc3d_csv, &parse_dlc3d_csv, nullptr, false, nullptr, nullptr, UpAxis::neg_y, false},
    {"trc", "trc", "TRC (first line 'PathFileType 4 ...')", &looks_like_trc, &adapt<&parse_trc>, &format_trc, false},
    {"c3d", "c3d", "C3D (binary motion capture, c3d.org)", &sniff_c3d, &adapt<&parse_c3d_file>, &encode_c3d, true},
    {"layout", "", "any delimited table described by --layout FILE.json", nullptr, &parse_layout_table, nullptr, false},
}};

std::string expected_list(std::string_view extension) {
  std::string out;
  for (const FormatEntry& f : k_formats)
    if ((extension.empty() && f.sniff) || (!extension.empty() && f.extension == extension))
      out += (out.empty() ? "" : "; ") + std::string(f.title);
  return out;
}

std::string known_names() {
  std::string out;
  for (const FormatEntry& f : k_formats) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

std::string writer_names() {
  std::string out;
  for (const FormatEntry& f : k_formats)
    if (f.format) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

constexpr std::string_view k_layout_hint =
    "; or describe its columns with --layout FILE.json (papilio inspect FILE prints a guessed layout)";

// Among the rows matching `match`, the one whose sniffer accepts `head`, or the only row.
template <class Match>
Expected<const FormatEntry*> pick(const std::string& source, std::string_view head, Match match,
                                  std::string_view what) {
  std::vector<const FormatEntry*> candidates;
  for (const FormatEntry& f : k_formats)
    if (match(f)) candidates.push_back(&f);
  if (candidates.size() == 1) return candidates.front();
  for (const FormatEntry* f : candidates)
    if (f->sniff && f->sniff(head)) return f;
  return bad_data(source + ": first line " + detail::quote(detail::first_line(head)) + " matches no " +
                  std::string(what) + " format; expected " +
                  expected_list(candidates.empty() ? "" : candidates[0]->extension) + std::string(k_layout_hint));
}

}  // namespace

std::span<const FormatEntry> format_table() { return k_formats; }

const FormatEntry* find_format(std::string_view name) {
  for (const FormatEntry& f : k_formats)
    if (f.name == name) return &f;
  return nullptr;
}

Expected<const FormatEntry*> choose_reader(const std::string& source, std::string_view extension,
                                           std::string_view head, const std::optional<std::string>& format) {
  if (format) {
    const std::string name = detail::lower(*format);
    const FormatEntry* exact = find_format(name);
    bool shares_extension = false;
    for (const FormatEntry& f : k_formats) shares_extension |= (f.extension == name && &f != exact);
    if (exact && !shares_extension) return exact;
    if (!exact && !shares_extension)
      return usage_error("--format " + *format + ": unknown format (known: " + known_names() + ")");
    return pick(source, head, [&](const FormatEntry& f) { return f.extension == name; }, name);
  }
  const std::string ext = detail::lower(extension);
  bool known_extension = false;
  for (const FormatEntry& f : k_formats) known_extension |= !ext.empty() && f.extension == ext;
  if (known_extension) return pick(source, head, [&](const FormatEntry& f) { return f.extension == ext; }, "." + ext);
  for (const FormatEntry& f : k_formats)
    if (f.sniff && f.sniff(head)) return &f;
  return usage_error(source + ": unknown extension '" + (ext.empty() ? "" : "." + ext) +
                     "' and the content matches no format (known: " + known_names() + "); give --format" +
                     std::string(k_layout_hint));
}

Expected<const FormatEntry*> choose_writer(const std::string& target, std::string_view extension,
                                           const std::optional<std::string>& format) {
  if (format) {
    const std::string name = detail::lower(*format);
    const FormatEntry* f = find_format(name);
    if (f && f->format) return f;
    if (f) return usage_error("--format " + *format + ": papilio reads this format but does not write it (writes: " +
                              writer_names() + ")");
    return usage_error("--format " + *format + ": unknown format (known: " + known_names() + ")");
  }
  const std::string ext = detail::lower(extension);
  for (const FormatEntry& f : k_formats)
    if (!ext.empty() && f.extension == ext && f.format) return &f;
  return usage_error(target + ": unknown extension '" + (ext.empty() ? "" : "." + ext) +
                     "' for output (writes: " + writer_names() + "); give --format");
}

}  // namespace papilio::io

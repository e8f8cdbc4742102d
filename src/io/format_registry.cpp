#include <papilio/io/format_registry.hpp>

#include <array>
#include <span>

#include <papilio/io/c3d.hpp>
#include <papilio/io/papilio_csv.hpp>
#include <papilio/io/qtm_tsv.hpp>
#include <papilio/io/trc_format.hpp>
#include <papilio/io/txt_format.hpp>
#include <papilio/io/vicon_csv.hpp>

#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

// C3D stores floats: it has no text precision.
Expected<std::string> encode_c3d_file(const Capture& capture, const NumberFormat&) { return encode_c3d(capture); }

// One row per format. The first row with an extension is that extension's writer.
const std::array<FormatEntry, 6> k_formats{{
    {"txt", "txt", "dataset text (9 columns: thorax, right wing, left wing)", nullptr, &parse_txt, &format_txt,
     false, &read_txt_file, &write_txt},
    {"tsv", "tsv", "Qualisys QTM TSV (NO_OF_FRAMES ... MARKER_NAMES)", &looks_like_qtm_tsv, &parse_qtm_tsv,
     &format_qtm_tsv, false},
    {"csv", "csv", "papilio CSV (first line 'frame,time,<m>_x,<m>_y,<m>_z,<m>_fill,<m>_error_mm,...')",
     &looks_like_papilio_csv, &parse_papilio_csv, &format_papilio_csv, true},
    {"vicon", "csv", "Vicon Nexus CSV (first line 'Trajectories')", &looks_like_vicon_csv, &parse_vicon_csv,
     &format_vicon_csv, false},
    {"trc", "trc", "TRC (first line 'PathFileType 4 ...')", &looks_like_trc, &parse_trc, &format_trc, false},
    {"c3d", "c3d", "C3D (binary motion capture, c3d.org)", &sniff_c3d, &parse_c3d_file, &encode_c3d_file, true},
}};

std::string expected_list(std::string_view extension) {
  std::string out;
  for (const FormatEntry& f : k_formats)
    if (extension.empty() || f.extension == extension) out += (out.empty() ? "" : "; ") + std::string(f.title);
  return out;
}

std::string known_names() {
  std::string out;
  for (const FormatEntry& f : k_formats) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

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
                  std::string(what) + " format; expected " + expected_list(candidates.empty() ? "" : candidates[0]->extension));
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
  for (const FormatEntry& f : k_formats) known_extension |= f.extension == ext;
  if (known_extension) return pick(source, head, [&](const FormatEntry& f) { return f.extension == ext; }, "." + ext);
  for (const FormatEntry& f : k_formats)
    if (f.sniff && f.sniff(head)) return &f;
  return usage_error(source + ": unknown extension '" + (ext.empty() ? "" : "." + ext) +
                     "' and the content matches no format (known: " + known_names() + "); give --format");
}

Expected<const FormatEntry*> choose_writer(const std::string& target, std::string_view extension,
                                           const std::optional<std::string>& format) {
  if (format) {
    const std::string name = detail::lower(*format);
    if (const FormatEntry* f = find_format(name)) return f;
    return usage_error("--format " + *format + ": unknown format (known: " + known_names() + ")");
  }
  const std::string ext = detail::lower(extension);
  for (const FormatEntry& f : k_formats)
    if (f.extension == ext) return &f;
  return usage_error(target + ": unknown extension '" + (ext.empty() ? "" : "." + ext) +
                     "' for output (known formats: " + known_names() + "); give --format");
}

}  // namespace papilio::io

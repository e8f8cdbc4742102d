#include "io/detail/txt_parallel.hpp"

#include <algorithm>
#include <cstring>
#include <string_view>
#include <vector>

#include <papilio/core/parallel.hpp>
#include <papilio/io/txt_format.hpp>

#include "io/detail/capture_builder.hpp"
#include "io/detail/file_lines.hpp"
#include "io/detail/text_scan.hpp"
#include "io/detail/txt_rows.hpp"

namespace papilio::io::detail {
namespace {

// One piece of a block, parsed on its own: its rows, its line count, the comments before its first
// row (they count only when no earlier piece had a row), and its first bad line.
struct Piece {
  std::string_view text;
  std::vector<double> rows;  // k_txt_columns per data row
  std::vector<std::string_view> leading_comments;
  std::size_t n_lines = 0;
  std::size_t bad_line = 0;  // 1-based within the piece; 0 = none
  std::string_view bad_text;
  std::size_t first_frame = 0;
};

void parse_piece(Piece& piece, const std::string& source) {
  LineCursor lines(piece.text);
  std::string_view line;
  double row[k_txt_columns];
  while (lines.next(line)) {
    const std::string_view content = trim(line);
    if (content.empty()) continue;
    if (content.front() == '#') {
      if (piece.rows.empty()) piece.leading_comments.push_back(content);
      continue;
    }
    if (!parse_txt_row(line, lines.line_number(), source, row)) {
      piece.bad_line = lines.line_number();
      piece.bad_text = line;
      break;
    }
    piece.rows.insert(piece.rows.end(), row, row + k_txt_columns);
  }
  piece.n_lines = lines.line_number();
}

// Cuts `text` (whole lines) into about pieces.size() pieces at line ends; each piece keeps its
// rows' storage from the previous block (fresh pages cost a fault each).
void cut(std::string_view text, std::vector<Piece>& pieces) {
  const std::size_t n = pieces.size();
  std::size_t begin = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t end = i + 1 == n ? text.size() : std::max(begin, text.size() * (i + 1) / n);
    if (end < text.size()) {
      const std::size_t nl = text.find('\n', end);
      end = nl == std::string_view::npos ? text.size() : nl + 1;
    }
    Piece& p = pieces[i];
    p.text = text.substr(begin, end - begin);
    p.rows.clear();
    p.rows.reserve(p.text.size() / 2 + k_txt_columns);  // the most rows the text can hold; untouched pages are free
    p.leading_comments.clear();
    p.n_lines = p.bad_line = p.first_frame = 0;
    begin = end;
  }
}

class TxtBlocks {
 public:
  TxtBlocks(const std::string& source, const TxtParallelOptions& options)
      : m_source(source), m_options(options), m_builder(markers()) {}

  // Parses one block of whole lines. Fails on its first bad line, numbered within the file.
  Status add(std::string_view text, std::size_t file_bytes, std::size_t bytes_done) {
    const std::size_t n = std::clamp<std::size_t>(text.size() / std::max<std::size_t>(1, m_options.min_piece_bytes), 1,
                                                  thread_count(m_options.n_threads));
    std::vector<Piece>& pieces = m_pieces;
    pieces.resize(n);
    cut(text, pieces);
    parallel_for(pieces.size(), m_options.n_threads, [&](std::size_t i) { parse_piece(pieces[i], m_source); });
    std::size_t new_frames = 0;
    for (Piece& p : pieces) {
      if (p.bad_line) return bad_line(p);
      if (m_builder.n_frames() + new_frames == 0)
        for (std::string_view comment : p.leading_comments) read_txt_comment(comment, m_header);
      p.first_frame = m_builder.n_frames() + new_frames;
      new_frames += p.rows.size() / k_txt_columns;
      m_lines += p.n_lines;
    }
    reserve(new_frames, file_bytes, bytes_done + text.size());
    m_builder.append_frames(new_frames);
    parallel_for(pieces.size(), m_options.n_threads, [&](std::size_t i) { scatter(pieces[i]); });
    return {};
  }

  Expected<Capture> finish(std::optional<double> rate_hz) {
    if (m_builder.n_frames() == 0)
      return bad_data(m_source + ": no data rows (empty file?); expected lines of 9 numbers");
    const double rate = rate_hz.value_or(m_header.rate_hz.value_or(k_txt_default_rate_hz));
    PAPILIO_CHECK(check_file_rate(rate, m_source));
    Capture capture = m_builder.finish(rate, m_source);
    for (std::size_t i = 0; i < 3; ++i) capture.marker(i).name = m_header.names[i];
    return capture;
  }

 private:
  static std::vector<Marker> markers() {
    std::vector<Marker> out;
    for (Role role : k_txt_roles) out.push_back({"", role});
    return out;
  }

  // The serial parser's message for the bad line, with its line number in the file.
  Error bad_line(const Piece& p) const {
    double row[k_txt_columns];
    return parse_txt_row(p.bad_text, m_lines + p.bad_line, m_source, row).error();
  }

  // Storage for the whole file at the first block's frames per byte (+15%: rows vary in length),
  // allocated once; a file that holds more grows by half.
  void reserve(std::size_t new_frames, std::size_t file_bytes, std::size_t bytes_done) {
    const std::size_t frames = m_builder.n_frames() + new_frames;
    if (m_builder.n_frames() > 0 || frames == 0 || file_bytes <= bytes_done) return;
    const double per_byte = double(frames) / double(bytes_done);
    m_builder.reserve_frames(frames + std::size_t(per_byte * double(file_bytes - bytes_done) * 1.15));
  }

  void scatter(const Piece& p) {
    const std::size_t n = p.rows.size() / k_txt_columns;
    for (std::size_t c = 0; c < k_txt_columns; ++c) {
      double* out = m_builder.series(c) + p.first_frame;
      for (std::size_t f = 0; f < n; ++f) out[f] = p.rows[f * k_txt_columns + c];
    }
  }

  const std::string& m_source;
  const TxtParallelOptions& m_options;
  CaptureBuilder m_builder;
  TxtHeader m_header;
  std::size_t m_lines = 0;  // lines of the file before the current block
  std::vector<Piece> m_pieces;
};

}  // namespace

Expected<Capture> read_txt_parallel(const std::filesystem::path& path, const std::string& source,
                                    std::optional<double> rate_hz, const TxtParallelOptions& options) {
  PAPILIO_TRY(const InputFile file, InputFile::open(path));
  TxtBlocks blocks(source, options);
  std::string buffer;
  std::size_t kept = 0, done = 0;  // bytes of an unfinished last line carried over; bytes parsed
  bool is_first = true, at_end = false;
  while (!at_end) {
    buffer.resize(kept + std::max<std::size_t>(options.block_bytes, 1));
    PAPILIO_TRY(const std::size_t got, file.read(buffer.data() + kept, buffer.size() - kept));
    at_end = got == 0;
    buffer.resize(kept + got);
    std::string_view text(buffer);
    const std::size_t last_nl = text.rfind('\n');
    if (!at_end && last_nl == std::string_view::npos) {  // one line longer than the block: read on
      kept = buffer.size();
      continue;
    }
    const std::size_t whole = at_end ? text.size() : last_nl + 1;
    std::string_view lines = text.substr(0, whole);
    if (is_first) lines = strip_bom(lines);  // as FileLines drops it from the first line
    is_first = false;
    if (!lines.empty()) PAPILIO_CHECK(blocks.add(lines, file.bytes(), done));
    done += whole;
    kept = buffer.size() - whole;
    std::memmove(buffer.data(), buffer.data() + whole, kept);
  }
  return blocks.finish(rate_hz);
}

}  // namespace papilio::io::detail

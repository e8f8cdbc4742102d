#pragma once
// Output of large text files in blocks of frames: each block is formatted into its own buffer on
// one of several threads, and the blocks are handed to the sink in frame order. Memory is a few
// blocks, whatever the file's size; the bytes are identical to a single-threaded run.
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include <papilio/core/expected.hpp>
#include <papilio/io/format_registry.hpp>
#include <papilio/io/number_format.hpp>

namespace papilio::io::detail {

// Appends the text of frames [first, last) to `out`.
using FormatBlock = std::function<void(std::size_t first, std::size_t last, std::string& out)>;

// Formats frames [0, n_frames) in blocks of `frames_per_block` on up to hardware_concurrency
// threads (at most 8) and writes them through `sink` in order. Returns the sink's first failure.
Status write_blocks(std::size_t n_frames, std::size_t frames_per_block, const FormatBlock& format,
                    const ChunkSink& sink);

// Writes `value` in its shortest form that reads back bit-identical (std::to_chars), or
// `nan_text` for NaN, at `out`; returns the end. `out` must have room for 32 characters.
char* write_shortest(char* out, double value, std::string_view nan_text = "nan");
// The same for a float (an error estimate): shortest form of the float itself ("13.1").
char* write_shortest(char* out, float value, std::string_view nan_text = "nan");

// Writes `value` as `format` says: rounded half away from zero to format.decimals decimals
// ("-12.346", "0.000"; never "-0.000"), or its shortest exact form; NaN as `nan_text`. The one
// number path of every text writer. `out` must have room for 32 characters; values beyond 1e12
// in magnitude (never a position: readers refuse more than 1e9 mm) are written exactly.
char* write_number(char* out, double value, const NumberFormat& format, std::string_view nan_text = "nan");
// The same for an error estimate (a float): exact means the float's shortest form.
char* write_number(char* out, float value, const NumberFormat& format, std::string_view nan_text = "nan");

}  // namespace papilio::io::detail

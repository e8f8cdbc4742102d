#pragma once
// The reader of format "layout": any delimited table, as a TableLayout (io/table_layout.hpp)
// describes it.
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/parse_context.hpp>

namespace papilio::io {

// Lines are counted from 1 as an editor shows them (blank and comment lines included); the
// header line names the columns the layout refers to by name. Rows are read from the first data
// line on (blank and comment lines skipped). Rate: context.rate_hz, else the layout's rate_hz,
// else the time (or frame and time) column; else a usage error. Positions are converted from the
// layout's units to mm; metadata["up_axis"] is the layout's, which parse_capture applies; a
// marker's role in the layout is set. Fails: usage without context.layout, or when a column the
// layout names is not in the header (the message lists the header's names); bad_data (source
// and line) on cells that are not numbers, frame numbers that do not increase, no rows.
Expected<Capture> parse_layout_table(std::string_view text, const ParseContext& context);

}  // namespace papilio::io

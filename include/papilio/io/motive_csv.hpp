#pragma once
// OptiTrack Motive CSV export, format versions 1.2x (Motive 2 and 3), with or without its header
// line. The rows are found by what they hold, not by their line number:
//   Format Version,1.23,Take Name,...,Export Frame Rate,120,...,Length Units,Meters,...   (optional)
//   ,Type,Rigid Body,...,Rigid Body Marker,...,Marker,...
//   ,Name,RB1,...,RB1:Marker1,...,Unlabeled 1000,...
//   ,ID,1,...                          (optional, as is a ,Parent,... row)
//   ,,Rotation,...,Position,Position,Position,Mean Marker Error,...,Marker Quality,...
//   Frame,Time (Seconds),X,Y,Z,W,X,Y,Z,,...
//   0,0.000000,...
// Cells may be quoted; CRLF or LF; a last empty cell is fine. Every Position triple is a marker:
// Marker (measured; "Unlabeled N" kept by name, fragments for the clean stage), Rigid Body and
// Bone (their position), Rigid Body Marker and Bone Marker (solved marker positions); the last
// four are marked FillMethod::solved and never given a role by guessing. Names repeated across
// types get the type in brackets ("RB1:Marker1 (rigid body marker)"). Rotations and Marker Quality
// are not markers (counted in metadata); Mean Marker Error is the residual (mm) of its rigid body
// or bone. Blank cells are missing. The first row is frame 0; a jump in the Frame column keeps the
// rows' place in time (frames between missing, warned). Length Units Meters / Centimeters /
// Millimeters convert to mm (without the header line: Meters, Motive's default, warned). An export
// with no header rows at all (numbers from the first line: Frame, Time, X, Y, Z, ...; read only
// with --format motive) is read as markers "Marker 1", ... of three columns each, warned. Motive
// is +Y up: parse_capture turns it to papilio's +Z up.
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/parse_context.hpp>

namespace papilio::io {

// True when the first line starts "Format Version," or is a ",Type,..." row.
bool looks_like_motive_csv(std::string_view head);

// Rate: context.rate_hz, else Export Frame Rate, else Capture Frame Rate, else the Time column;
// none of them is a usage error asking for --rate. Fails (bad_data naming source and line): the
// header ends before the Frame/Time row or has no measure row, a Position without its X, Y and Z,
// an unknown Length Units, a frame number that is not a whole number or does not increase, a cell
// that is not a number, no rows. Short rows (cells missing at the end) are read with a warning.
Expected<Capture> parse_motive_csv(std::string_view text, const ParseContext& context);

}  // namespace papilio::io

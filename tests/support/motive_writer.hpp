#pragma once
// Writes a capture as an OptiTrack Motive CSV (format 1.23) the way Motive exports a take of
// labelled markers, for the reader's tests: the key/value line, Type/Name/ID, measure and axis
// rows, every marker of type Marker; positions in the chosen length unit, turned from papilio's
// +Z up to Motive's +Y up ((x, y, z) -> (x, z, -y), the inverse of the reader's turn). papilio
// has no Motive writer (it only reads the format); this one exists for round trips.
#include <string>

#include <papilio/core/capture.hpp>

namespace papilio::test {

struct MotiveWriteOptions {
  std::string length_units = "Meters";  // Meters, Centimeters or Millimeters
  bool crlf = true;
  bool key_line = true;                 // the first "Format Version,1.23,..." line
  std::size_t first_frame = 0;          // the Frame number of the first row
};

std::string motive_csv_text(const Capture& capture, const MotiveWriteOptions& options = {});

}  // namespace papilio::test

#pragma once
// What `papilio inspect` (and Python's papilio.inspect) reports on a capture: the io summary
// (format, rate, frames, markers with roles, missing samples and gaps, warnings) and, when the
// capture has a thorax and both wings, whether the left wing is an exact mirror of the right.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <papilio/core/capture.hpp>
#include <papilio/fill/mirror_check.hpp>
#include <papilio/io/inspect.hpp>

namespace papilio::pipeline {

struct InspectReport {
  io::CaptureSummary summary;
  std::optional<fill::MirrorReport> mirror;  // none without the thorax and both wings
};

InspectReport inspect(const Capture& capture);

// io::to_text of the summary, then the mirror section.
std::string inspect_text(const InspectReport& report);

// io::to_json of the summary with "mirror": fill::mirror_to_json, or null.
nlohmann::json inspect_json(const InspectReport& report);

}  // namespace papilio::pipeline

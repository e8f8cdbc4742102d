#pragma once
// What `papilio inspect` (and Python's papilio.inspect) reports on a capture: the io summary
// (format, rate, frames, markers with roles, missing samples and gaps, warnings); when the capture
// has a thorax and both wings, whether the left wing is an exact mirror of the right; and what the
// clean stage would change (run on a copy).
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <papilio/clean/clean.hpp>
#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/fill/mirror_check.hpp>
#include <papilio/io/inspect.hpp>

namespace papilio::pipeline {

struct InspectReport {
  io::CaptureSummary summary;
  std::optional<fill::MirrorReport> mirror;  // none without the thorax and both wings
  clean::CleanReport clean;                  // the clean stage's preview
};

// Fails as clean::clean_capture does.
Expected<InspectReport> inspect(const Capture& capture);

// io::to_text of the summary, then the mirror and clean sections.
std::string inspect_text(const InspectReport& report);

// io::to_json of the summary with "mirror": fill::mirror_to_json (or null) and "clean":
// clean::report_json.
nlohmann::json inspect_json(const InspectReport& report);

}  // namespace papilio::pipeline

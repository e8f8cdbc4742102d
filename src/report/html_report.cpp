#include <papilio/report/html_report.hpp>

#include <papilio/core/atomic_file.hpp>
#include <papilio/core/html_text.hpp>

#include "report/bundle.hpp"

namespace papilio::report {
namespace {

// Makes JSON safe inside <script type="application/json">: "</" cannot close the element.
std::string escape_for_script(std::string json) {
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.replace(at, 2, "<\\/");
  return json;
}

}  // namespace

std::string render_html(const Capture& processed, const Capture* raw, const ReportData& extras) {
  const std::string data = escape_for_script(report_json(processed, raw, extras));
  auto source = processed.metadata.find("source");
  const std::string title = extras.title.empty()
      ? "papilio report: " + (source != processed.metadata.end() ? source->second : std::string("capture"))
      : extras.title;
  std::string html;
  html.reserve(data.size() + detail::bundle_js().size() + detail::bundle_css().size() + 1024);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
          "<meta name=\"generator\" content=\"papilio " PAPILIO_VERSION "\">\n<title>";
  html += escape_html(title);
  html += "</title>\n<style>\n";
  html += detail::bundle_css();
  html += "\n</style>\n</head>\n<body>\n<div id=\"app\"></div>\n"
          "<script type=\"application/json\" id=\"papilio-data\">";
  html += data;
  html += "</script>\n<script>\n";
  html += detail::bundle_js();
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

Status write_html(const std::filesystem::path& path, const Capture& processed, const Capture* raw,
                  const ReportData& extras) {
  return write_file_atomic(path, render_html(processed, raw, extras));
}

}  // namespace papilio::report

#pragma once
// Report inputs for tests that must not depend on the analyze stage: a synthetic flight with a
// filled gap (raw and processed captures) and hand-computed figures of the paper's Figures 8-11.
#include <papilio/core/capture.hpp>
#include <papilio/report/report_data.hpp>

namespace papilio::test {

struct ReportFixture {
  Capture raw;        // the flapping flight with a right-wing gap (frames 100-119) and a thorax gap
  Capture processed;  // the same with the gaps filled (symmetry / spline fill records)
  report::ReportData extras;
};

// Every figure id of report::figure_ids() has at least one panel with finite data; the spectrum
// panel marks its largest peak.
ReportFixture make_report_fixture();

}  // namespace papilio::test

#include <papilio/report/report_data.hpp>

namespace papilio::report {

const std::vector<std::string>& figure_ids() {
  static const std::vector<std::string> k_ids = {"trajectories", "velocity", "undulation",
                                                 "flapping", "euler", "spectrum"};
  return k_ids;
}

const Figure* find_figure(const ReportData& data, const std::string& id) {
  for (const Figure& f : data.figures)
    if (f.id == id) return &f;
  return nullptr;
}

}  // namespace papilio::report

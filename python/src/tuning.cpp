// papilio.bench_fill and papilio.tune: the paper's Section 5 experiments on complete flights, with
// the CLI's JSON as the result.
#include "bindings.hpp"
#include "read_options.hpp"

#include <papilio/pipeline/bench_fill.hpp>
#include <papilio/pipeline/tune_run.hpp>
#include <papilio/tune/tune_report.hpp>

namespace papilio::python {
namespace {

// Flights given as paths (read with the reading keywords, named as the CLI names them) or as
// Captures (named by the file name of their source).
std::vector<tune::TruthFlight> truth_flights(const py::sequence& flights, const py::kwargs& read_kwargs,
                                             std::string_view function, std::vector<std::string>& warnings) {
  std::vector<std::filesystem::path> paths;
  std::vector<Capture> captures;
  for (py::handle f : flights) {
    if (py::isinstance<Capture>(f)) {
      const Capture& c = f.cast<const Capture&>();
      const auto source = c.metadata.find("source");
      paths.emplace_back(source != c.metadata.end() ? source->second : "capture" + std::to_string(paths.size() + 1));
      captures.push_back(c);
    } else {
      paths.push_back(f.cast<std::filesystem::path>());
    }
  }
  if (!captures.empty() && captures.size() != paths.size())
    throw py::type_error(std::string(function) + "(): flights must be all paths or all Captures");
  if (!captures.empty()) {
    const auto names = pipeline::flight_names(paths);
    std::vector<tune::TruthFlight> out;
    for (std::size_t i = 0; i < captures.size(); ++i) out.push_back({names[i], std::move(captures[i])});
    return out;
  }
  const io::ReadOptions read = read_options(read_kwargs, function);
  return take(without_gil([&] { return pipeline::load_truth_flights(paths, read, warnings); }));
}

py::dict with_warnings(py::object json, const std::vector<std::string>& warnings) {
  py::dict out = json.cast<py::dict>();
  out["warnings"] = warnings;
  return out;
}

py::dict bench_fill(const py::sequence& flights, const pipeline::BenchSettings& settings, const py::kwargs& read) {
  const tune::BenchOptions options = take(pipeline::make_bench_options(settings));
  std::vector<std::string> warnings;
  auto truth = truth_flights(flights, read, "bench_fill", warnings);
  const tune::BenchResult result =
      take(without_gil([&] { return pipeline::bench_fill_flights(std::move(truth), options, warnings); }));
  return with_warnings(to_python(tune::bench_to_json(result)), warnings);
}

py::dict tune_flights(const py::sequence& flights, const pipeline::TuneSettings& settings,
                      const std::optional<std::filesystem::path>& groups, const py::kwargs& read) {
  const tune::TuneOptions options = take(pipeline::make_tune_options(settings));
  std::vector<std::string> warnings;
  auto truth = truth_flights(flights, read, "tune", warnings);
  const pipeline::TuneRun run =
      take(without_gil([&] { return pipeline::tune_flights(std::move(truth), groups, options, warnings); }));
  py::dict out = with_warnings(to_python(tune::tune_to_json(run.result, options, run.context)), warnings);
  out["params"] = to_python(tune::params_json(run.result.all.chosen.config, options.grid.method));
  return out;
}

}  // namespace

void bind_tuning(py::module_& m) {
  const pipeline::BenchSettings b;
  m.def(
      "bench_fill",
      [](const py::sequence& flights, std::string protocol, std::size_t seeds, std::uint64_t first_seed,
         std::vector<std::string> methods, std::size_t step_m, std::size_t sg_window, std::size_t sg_order,
         bool smooth, std::size_t threads, const py::kwargs& read) {
        const pipeline::BenchSettings settings{protocol, seeds, first_seed, methods, step_m, sg_window, sg_order,
                                               smooth, threads};
        return bench_fill(flights, settings, read);
      },
      py::arg("flights"), py::kw_only(), py::arg("protocol") = b.protocol, py::arg("seeds") = b.n_seeds,
      py::arg("first_seed") = b.first_seed, py::arg("methods") = b.methods, py::arg("step_m") = b.step_m,
      py::arg("sg_window") = b.sg_window, py::arg("sg_order") = b.sg_order, py::arg("smooth") = b.smooth_paper,
      py::arg("threads") = b.n_threads,
      "bench_fill(flights, *, protocol='random30', seeds=5, first_seed=1, methods=[], step_m=8, sg_window=19, "
      "sg_order=13, smooth=True, threads=0, **read_options) -> dict\n\n"
      "The paper's Section 5.1 experiment, as `papilio bench-fill --json`: on complete flights (paths, read with "
      "papilio.read's options, or Captures; a flight with gaps is cut to its longest complete stretch) the left "
      "wing is wiped by a seeded protocol (random30, random60, phase, both-wings), refilled by each method "
      "(methods: default all) and scored (Eq. 5-6). The dict also has 'warnings'.");
  const pipeline::TuneSettings t;
  m.def(
      "tune",
      [](const py::sequence& flights, std::string method, std::string search, std::string protocol,
         std::size_t seeds, std::uint64_t first_seed, std::optional<std::filesystem::path> groups,
         std::size_t threads, const py::kwargs& read) {
        const pipeline::TuneSettings settings{search, protocol, method, seeds, first_seed, threads};
        return tune_flights(flights, settings, groups, read);
      },
      py::arg("flights"), py::kw_only(), py::arg("method") = t.method, py::arg("search") = t.search,
      py::arg("protocol") = t.protocol, py::arg("seeds") = t.n_seeds, py::arg("first_seed") = t.first_seed,
      py::arg("groups") = py::none(), py::arg("threads") = t.n_threads,
      "tune(flights, *, method='paper', search='grid', protocol='random30', seeds=5, first_seed=1, groups=None, "
      "threads=0, **read_options) -> dict\n\n"
      "Chooses m, n, k for a fill method on complete flights (exhaustive grid, or the paper's GA with "
      "search='ga'), cross-validated by the groups file (lines 'FLIGHT GROUP') or leaving one flight out, as "
      "`papilio tune --json`. The dict also has 'params' (what --params-out writes, for process(params=...) "
      "once saved) and 'warnings'.");
}

}  // namespace papilio::python

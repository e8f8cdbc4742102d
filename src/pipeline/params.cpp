// ProcessOptions: validation and the --params JSON file.
#include <papilio/pipeline/process.hpp>

#include <fmt/core.h>

#include <papilio/core/atomic_file.hpp>

namespace papilio::pipeline {
namespace {

constexpr std::string_view k_known_keys = "method, step_m, max_gap_frames, sg_window, sg_order, clean, hankel";

Expected<std::size_t> read_count(const nlohmann::json& value, const std::string& source, const std::string& key) {
  if (!value.is_number_integer() || value.get<long long>() < 0)
    return bad_data(fmt::format("{}: '{}' must be a non-negative integer (got {})", source, key, value.dump()));
  return std::size_t(value.get<long long>());
}

Status apply_key(ProcessOptions& options, const std::string& key, const nlohmann::json& value,
                 const std::string& source) {
  if (key == "method") {
    if (!value.is_string()) return bad_data(fmt::format("{}: 'method' must be a string (got {})", source, value.dump()));
    options.fill.method = value.get<std::string>();
  } else if (key == "step_m") {
    PAPILIO_TRY(options.fill.step_m, read_count(value, source, key));
  } else if (key == "max_gap_frames") {
    PAPILIO_TRY(options.fill.max_gap_frames, read_count(value, source, key));
  } else if (key == "sg_window") {
    PAPILIO_TRY(options.smooth.window_frames, read_count(value, source, key));
  } else if (key == "sg_order") {
    PAPILIO_TRY(options.smooth.order, read_count(value, source, key));
  } else if (key == "clean" || key == "hankel") {
    if (!value.is_boolean())
      return bad_data(fmt::format("{}: '{}' must be true or false (got {})", source, key, value.dump()));
    (key == "clean" ? options.clean_enabled : options.fill.hankel) = value.get<bool>();
  } else {
    return bad_data(fmt::format("{}: unknown key '{}' (known: {})", source, key, k_known_keys));
  }
  return {};
}

}  // namespace

Status ProcessOptions::validate_fields() const {
  if (clean_enabled) PAPILIO_CHECK(clean.validate());
  PAPILIO_CHECK(fill.validate());
  if (smooth_enabled) PAPILIO_CHECK(smooth.validate());
  return {};
}

Status ProcessOptions::validate() const {
  PAPILIO_CHECK(validate_fields());
  if (fill_enabled && !fill.hankel && fill.method != "papilio")
    return usage_error(
        fmt::format("--no-hankel (params \"hankel\": false) applies to --method papilio only, not '{}'", fill.method));
  return {};
}

Expected<ProcessOptions> parse_params(std::string_view json_text, const std::string& source, ProcessOptions base) {
  const nlohmann::json doc = nlohmann::json::parse(json_text, nullptr, false);
  if (doc.is_discarded()) return bad_data(fmt::format("{}: not valid JSON", source));
  if (!doc.is_object())
    return bad_data(fmt::format("{}: expected a JSON object with keys {}", source, k_known_keys));
  for (const auto& [key, value] : doc.items()) PAPILIO_CHECK(apply_key(base, key, value, source));
  // Each value on its own: the combinations are checked once flags have overridden the file's.
  if (Status valid = base.validate_fields(); !valid)
    return usage_error(fmt::format("{}: {}", source, valid.error().message));
  return base;
}

Expected<ProcessOptions> load_params(const std::filesystem::path& path, ProcessOptions base) {
  PAPILIO_TRY(const std::string text, read_file(path));
  return parse_params(text, path.string(), std::move(base));
}

}  // namespace papilio::pipeline

namespace papilio::pipeline {

Expected<ProcessOptions> resolve_process_options(const std::optional<std::filesystem::path>& params,
                                                 const ProcessOverrides& overrides) {
  ProcessOptions options;
  if (params) {
    PAPILIO_TRY(options, load_params(*params));
  }
  const ProcessOverrides& o = overrides;
  if (o.method) options.fill.method = *o.method;
  if (o.step_m) options.fill.step_m = *o.step_m;
  if (o.max_gap_frames) options.fill.max_gap_frames = *o.max_gap_frames;
  if (o.sg_window) options.smooth.window_frames = *o.sg_window;
  if (o.sg_order) options.smooth.order = *o.sg_order;
  if (o.n_threads) options.n_threads = *o.n_threads;
  if (o.smooth) options.smooth_enabled = *o.smooth;
  if (o.fill) options.fill_enabled = *o.fill;
  if (o.extrapolate) options.fill.extrapolate = *o.extrapolate;
  if (o.hankel) options.fill.hankel = *o.hankel;
  if (o.clean) options.clean_enabled = *o.clean;
  if (o.clean_options) options.clean = *o.clean_options;
  PAPILIO_CHECK(options.validate());
  return options;
}

}  // namespace papilio::pipeline

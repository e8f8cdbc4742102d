#include "io/detail/c3d_parameters.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>

#include <fmt/core.h>

namespace papilio::io::detail {
namespace {

std::string upper(std::string text) {
  for (char& c : text) c = char(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

// Where one record's fields are; `end` is where the next record starts (or the buffer end for the last).
struct RecordSpan {
  std::size_t body = 0;  // first byte after the next-offset word
  std::size_t end = 0;
};

// Parses the body of a parameter record (type, dims, data, description) into `p`.
// False when the body does not fit in [body, end).
bool parse_parameter_body(const C3dBytes& bytes, RecordSpan span, C3dParameter& p) {
  auto type = bytes.i8(span.body);
  auto n_dims = bytes.u8(span.body + 1);
  if (!type || !n_dims) return false;
  p.type = *type;
  if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4) return false;
  std::size_t pos = span.body + 2;
  for (std::size_t d = 0; d < *n_dims; ++d) {
    auto dim = bytes.u8(pos++);
    if (!dim) return false;
    p.dims.push_back(*dim);
  }
  const std::size_t n_bytes = std::size_t(std::abs(p.type)) * p.element_count();
  if (!bytes.has(pos, n_bytes) || pos + n_bytes > span.end) return false;
  auto data = bytes.raw(pos, n_bytes);
  p.data.assign(data.begin(), data.end());
  pos += n_bytes;
  // The description is optional in practice (some writers omit its length byte).
  if (auto n_desc = bytes.u8(pos); n_desc && pos + 1 + *n_desc <= span.end)
    if (auto desc = bytes.text(pos + 1, *n_desc)) p.description = trim_c3d(*desc);
  return true;
}

std::string group_name(const std::map<int, std::string>& groups, int id) {
  auto it = groups.find(id);
  return it != groups.end() ? it->second : fmt::format("?{}", id);
}

}  // namespace

std::size_t C3dParameter::element_count() const {
  std::size_t n = 1;
  for (std::size_t d : dims) n *= d;
  return n;
}

bool C3dParameters::has_group(std::string_view group) const {
  return std::any_of(m_parameters.begin(), m_parameters.end(),
                     [&](const C3dParameter& p) { return same_name(p.group, group); });
}

const C3dParameter* C3dParameters::find(std::string_view group, std::string_view name) const {
  for (const C3dParameter& p : m_parameters)
    if (same_name(p.group, group) && same_name(p.name, name)) return &p;
  return nullptr;
}

std::optional<double> C3dParameters::element(const C3dParameter& p, std::size_t index) const {
  if (p.type == -1 || index >= p.element_count()) return std::nullopt;
  const std::size_t width = std::size_t(std::abs(p.type));
  if (p.data.size() < (index + 1) * width) return std::nullopt;
  const C3dBytes bytes(std::span<const std::byte>(p.data), m_processor);
  const std::size_t at = index * width;
  if (p.type == 1) return double(*bytes.u8(at));
  if (p.type == 2) return double(*bytes.i16(at));
  return double(*bytes.f32(at));
}

std::vector<double> C3dParameters::numbers(std::string_view group, std::string_view name) const {
  std::vector<double> out;
  const C3dParameter* p = find(group, name);
  if (!p || p->type == -1) return out;
  for (std::size_t i = 0; i < p->element_count(); ++i)
    if (auto v = element(*p, i)) out.push_back(*v);
  return out;
}

std::optional<double> C3dParameters::number(std::string_view group, std::string_view name, std::size_t index) const {
  const C3dParameter* p = find(group, name);
  return p ? element(*p, index) : std::nullopt;
}

std::optional<std::uint32_t> C3dParameters::count(std::string_view group, std::string_view name,
                                                  std::size_t index) const {
  auto value = number(group, name, index);
  if (!value || !std::isfinite(*value)) return std::nullopt;
  const C3dParameter* p = find(group, name);
  double v = *value;
  if (p->type == 2 && v < 0) v += 65536.0;  // counts are unsigned 16-bit in C3D
  if (v < 0 || v > 4294967295.0) return std::nullopt;
  return std::uint32_t(std::lround(v));
}

std::vector<std::string> C3dParameters::strings(std::string_view group, std::string_view name) const {
  std::vector<std::string> out;
  const C3dParameter* p = find(group, name);
  if (!p || p->type != -1) return out;
  const std::string_view all(reinterpret_cast<const char*>(p->data.data()), p->data.size());
  if (p->dims.size() <= 1) {
    out.push_back(trim_c3d(all));
    return out;
  }
  const std::size_t width = p->dims[0];
  if (width == 0) {
    std::size_t n = 1;  // strings of zero width (sample13 writes such descriptions)
    for (std::size_t d = 1; d < p->dims.size(); ++d) n *= p->dims[d];
    out.assign(n, std::string());
    return out;
  }
  for (std::size_t at = 0; at + width <= all.size(); at += width) out.push_back(trim_c3d(all.substr(at, width)));
  return out;
}

std::vector<std::string> C3dParameters::string_list(std::string_view group, std::string_view name) const {
  std::vector<std::string> out = strings(group, name);
  for (int suffix = 2; suffix < 1000; ++suffix) {
    const std::string next = std::string(name) + std::to_string(suffix);
    if (!find(group, next)) break;
    auto more = strings(group, next);
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

namespace {

// A name fit for a one-line message: control and non-ASCII bytes as '?', at most 40 characters.
std::string printable(const std::string& name) {
  std::string out;
  for (char c : name.substr(0, 40)) out += std::uint8_t(c) >= 0x20 && std::uint8_t(c) < 0x7f ? c : '?';
  return out;
}

struct ParseState {
  std::vector<C3dParameter> parameters;
  std::vector<int> group_ids;  // per parameter, resolved to names at the end
  std::map<int, std::string> groups;
  std::vector<std::pair<int, std::string>> malformed;  // (group id, parameter name)
};

void store_record(const C3dBytes& bytes, RecordSpan span, int id, const std::string& name, ParseState& state) {
  if (id < 0) {
    state.groups.emplace(-id, name);
    return;
  }
  C3dParameter p;
  p.name = name;
  if (!parse_parameter_body(bytes, span, p)) {
    state.malformed.emplace_back(id, name);
    return;
  }
  state.parameters.push_back(std::move(p));
  state.group_ids.push_back(id);
}

}  // namespace

C3dParameters parse_parameters(const C3dBytes& bytes, std::size_t section_offset, std::size_t section_end,
                               std::vector<std::string>& warnings) {
  ParseState state;
  std::size_t pos = section_offset + 4;
  for (std::size_t n_records = 0; pos < section_end; ++n_records) {
    auto name_length = bytes.i8(pos);
    auto id = bytes.i8(pos + 1);
    if (!name_length || *name_length == 0) break;  // end of the buffer or the end marker
    const std::size_t n_name = std::size_t(std::abs(int(*name_length)));
    auto name = bytes.text(pos + 2, n_name);
    auto offset = bytes.i16(pos + 2 + n_name);
    if (!id || !name || !offset) {
      warnings.push_back("parameter section: record " + std::to_string(n_records + 1) + " runs past the end of the file");
      break;
    }
    const std::size_t offset_at = pos + 2 + n_name;
    const RecordSpan span{offset_at + 2, *offset > 0 ? offset_at + std::size_t(*offset) : bytes.size()};
    const std::string record_name = upper(trim_c3d(*name));
    if (*id != 0) store_record(bytes, span, *id, record_name, state);
    if (*offset == 0) break;
    if (*offset < 2 || span.end > section_end) {
      const std::string full = *id > 0 ? group_name(state.groups, *id) + ":" + record_name : record_name;
      warnings.push_back(fmt::format("parameter section: record {} has an invalid offset {} to the next record; "
                                     "parameters after it are ignored", printable(full), *offset));
      break;
    }
    pos = span.end;
  }
  for (std::size_t i = 0; i < state.parameters.size(); ++i)
    state.parameters[i].group = group_name(state.groups, state.group_ids[i]);
  for (const auto& [group_id, name] : state.malformed)
    warnings.push_back(fmt::format("parameter section: parameter {}:{} is malformed; skipped",
                                   printable(group_name(state.groups, group_id)), printable(name)));
  return C3dParameters(bytes.processor(), std::move(state.parameters));
}

void C3dParameterWriter::add_group(int id, const std::string& name, const std::string& description) {
  std::string r;
  put_u8(r, std::uint8_t(name.size()));
  put_u8(r, std::uint8_t(std::int8_t(-id)));
  r += name;
  put_i16(r, std::int16_t(2 + 1 + description.size()));
  put_u8(r, std::uint8_t(description.size()));
  r += description;
  add_record(std::move(r));
}

namespace {

// A parameter record with its data already encoded.
std::string parameter_record(int group_id, const std::string& name, const std::string& description, int type,
                             const std::vector<std::size_t>& dims, const std::string& data) {
  std::string body;
  put_u8(body, std::uint8_t(std::int8_t(type)));
  put_u8(body, std::uint8_t(dims.size()));
  for (std::size_t d : dims) put_u8(body, std::uint8_t(d));
  body += data;
  put_u8(body, std::uint8_t(description.size()));
  body += description;
  std::string r;
  put_u8(r, std::uint8_t(name.size()));
  put_u8(r, std::uint8_t(group_id));
  r += name;
  put_i16(r, std::int16_t(2 + body.size()));
  return r + body;
}

}  // namespace

void C3dParameterWriter::add_int(int group_id, const std::string& name, const std::string& description,
                                 const std::vector<std::int16_t>& values, std::vector<std::size_t> dims) {
  std::string data;
  for (std::int16_t v : values) put_i16(data, v);
  add_record(parameter_record(group_id, name, description, 2, dims, data));
}

void C3dParameterWriter::add_float(int group_id, const std::string& name, const std::string& description,
                                   const std::vector<float>& values, std::vector<std::size_t> dims) {
  std::string data;
  for (float v : values) put_f32(data, v);
  add_record(parameter_record(group_id, name, description, 4, dims, data));
}

void C3dParameterWriter::add_strings(int group_id, const std::string& name, const std::string& description,
                                     const std::vector<std::string>& values, bool scalar) {
  std::size_t width = 1;
  for (const std::string& v : values) width = std::max(width, v.size());
  std::string data;
  for (const std::string& v : values) data += v + std::string(width - v.size(), ' ');
  std::vector<std::size_t> dims = scalar ? std::vector<std::size_t>{width} : std::vector<std::size_t>{width, values.size()};
  add_record(parameter_record(group_id, name, description, -1, dims, data));
}

std::size_t C3dParameterWriter::section_size() const {
  std::size_t n = 4;
  for (const std::string& r : m_records) n += r.size();
  return n;
}

std::string C3dParameterWriter::section() const {
  std::string out;
  out.reserve(n_blocks() * k_block_bytes);
  put_u8(out, 1);  // conventional first byte (ignored by readers)
  put_u8(out, 0x50);
  put_u8(out, std::uint8_t(n_blocks()));
  put_u8(out, std::uint8_t(Processor::intel));
  for (const std::string& r : m_records) out += r;
  if (!m_records.empty()) {
    const std::size_t last = out.size() - m_records.back().size();
    const std::size_t name_length = std::uint8_t(out[last]);
    patch_u16(out, last + 2 + name_length, 0);  // the last record's next-offset is 0: end of parameters
  }
  out.resize(n_blocks() * k_block_bytes, '\0');
  return out;
}

}  // namespace papilio::io::detail

#include <papilio/core/clean_record.hpp>

#include <array>
#include <cassert>
#include <utility>

namespace papilio {
namespace {

constexpr std::array<std::string_view, k_clean_kind_count> k_kind_names{"none", "relabelled", "rejected", "fragment",
                                                                         "moved"};

const std::map<std::size_t, CleanRecord::Entry>& empty_entries() {
  static const std::map<std::size_t, CleanRecord::Entry> empty;
  return empty;
}

}  // namespace

std::string_view to_string(CleanKind kind) {
  const auto i = std::size_t(kind);
  return i < k_kind_names.size() ? k_kind_names[i] : "unknown";
}

std::optional<CleanKind> clean_kind_from_string(std::string_view name) {
  for (std::size_t i = 0; i < k_kind_names.size(); ++i)
    if (k_kind_names[i] == name) return CleanKind(i);
  return std::nullopt;
}

std::uint16_t CleanRecord::intern(std::string_view detail) {
  for (std::size_t i = 0; i < m_details.size(); ++i)
    if (m_details[i] == detail) return std::uint16_t(i);
  assert(m_details.size() < 65535);
  m_details.emplace_back(detail);
  return std::uint16_t(m_details.size() - 1);
}

void CleanRecord::set(std::size_t frame, std::size_t marker, CleanKind kind, std::string_view detail,
                      const Eigen::Vector3d& raw_mm) {
  if (m_by_marker.size() <= marker) m_by_marker.resize(marker + 1);
  auto [it, inserted] = m_by_marker[marker].try_emplace(frame);
  if (inserted) {
    it->second.raw_mm = raw_mm;
    ++m_size;
  }
  it->second.kind = kind;
  it->second.detail = intern(detail);
}

bool CleanRecord::set_raw(std::size_t frame, std::size_t marker, const Eigen::Vector3d& raw_mm) {
  if (marker >= m_by_marker.size()) return false;
  const auto it = m_by_marker[marker].find(frame);
  if (it == m_by_marker[marker].end()) return false;
  it->second.raw_mm = raw_mm;
  return true;
}

const CleanRecord::Entry* CleanRecord::find(std::size_t frame, std::size_t marker) const {
  if (marker >= m_by_marker.size()) return nullptr;
  const auto it = m_by_marker[marker].find(frame);
  return it == m_by_marker[marker].end() ? nullptr : &it->second;
}

std::string CleanRecord::text(const Entry& entry) const {
  if (entry.kind == CleanKind::none) return {};
  std::string out(to_string(entry.kind));
  const std::string_view d = detail(entry);
  if (!d.empty()) out.append(":").append(d);
  return out;
}

const std::map<std::size_t, CleanRecord::Entry>& CleanRecord::marker_entries(std::size_t marker) const {
  return marker < m_by_marker.size() ? m_by_marker[marker] : empty_entries();
}

CleanRecord CleanRecord::slice(std::size_t first, std::size_t count) const {
  CleanRecord out;
  for (std::size_t m = 0; m < m_by_marker.size(); ++m)
    for (auto it = m_by_marker[m].lower_bound(first); it != m_by_marker[m].end() && it->first < first + count; ++it)
      out.set(it->first - first, m, it->second.kind, detail(it->second), it->second.raw_mm);
  return out;
}

CleanRecord CleanRecord::remap_markers(const std::vector<std::optional<std::size_t>>& new_index) const {
  CleanRecord out;
  for (std::size_t m = 0; m < m_by_marker.size() && m < new_index.size(); ++m) {
    if (!new_index[m]) continue;
    for (const auto& [frame, entry] : m_by_marker[m]) out.set(frame, *new_index[m], entry.kind, detail(entry), entry.raw_mm);
  }
  return out;
}

std::optional<CleanText> parse_clean_text(std::string_view text) {
  const std::size_t colon = text.find(':');
  const auto kind = clean_kind_from_string(text.substr(0, colon));
  if (!kind) return std::nullopt;
  CleanText out{*kind, {}};
  if (colon != std::string_view::npos) out.detail = std::string(text.substr(colon + 1));
  return out;
}

}  // namespace papilio

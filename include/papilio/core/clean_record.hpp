#pragma once
// The clean stage's per-sample record (src/clean): for every sample the stage changed, what it did
// and the coordinates the input held there, so that nothing the input held is lost. It sits beside
// the fill record in Capture and every writer that keeps the fill record keeps this one too.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace papilio {

// What the clean stage did to one sample (one marker in one frame).
enum class CleanKind : std::uint8_t {
  none = 0,        // untouched
  relabelled = 1,  // the sample now holds what the input had under another marker (detail: that marker)
  rejected = 2,    // taken out as a fault and made missing for the fill (detail: the reason, e.g. "spike")
  fragment = 3,    // joined from an unlabelled fragment trajectory (detail: the fragment's name)
  moved = 4,       // a fragment's sample joined into a labelled marker (detail: that marker); now missing here
};
inline constexpr int k_clean_kind_count = 5;

std::string_view to_string(CleanKind kind);
std::optional<CleanKind> clean_kind_from_string(std::string_view name);

// Sparse: only changed samples have an entry. Markers are indices into the owning Capture.
class CleanRecord {
 public:
  struct Entry {
    CleanKind kind = CleanKind::none;
    std::uint16_t detail = 0;  // index into details()
    Eigen::Vector3d raw_mm = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  };

  bool empty() const { return m_size == 0; }
  std::size_t size() const { return m_size; }  // number of changed samples

  // Records a change. `raw_mm` is what the input held in this marker at this frame (NaN: it was
  // missing). A second change of the same sample replaces kind and detail but keeps the first raw
  // coordinates, which are the input's.
  void set(std::size_t frame, std::size_t marker, CleanKind kind, std::string_view detail,
           const Eigen::Vector3d& raw_mm);
  // Replaces the input's coordinates of a sample already recorded (readers restoring a record);
  // false when the sample has no entry.
  bool set_raw(std::size_t frame, std::size_t marker, const Eigen::Vector3d& raw_mm);
  // The entry of a sample, nullptr when it was not changed.
  const Entry* find(std::size_t frame, std::size_t marker) const;
  std::string_view detail(const Entry& entry) const { return m_details[entry.detail]; }
  // Every detail string; Entry::detail indexes it.
  const std::vector<std::string>& details() const { return m_details; }
  // "relabelled:LW", "rejected:spike", "fragment:Unlabeled 1003"; empty for none.
  std::string text(const Entry& entry) const;

  // Entries of one marker by frame (empty map when none).
  const std::map<std::size_t, Entry>& marker_entries(std::size_t marker) const;
  std::size_t n_marker_slots() const { return m_by_marker.size(); }

  // The record restricted to frames [first, first + count), renumbered from 0.
  CleanRecord slice(std::size_t first, std::size_t count) const;
  // The record with markers renumbered: new_index[m] is marker m's new index, or nullopt when it
  // is dropped (its entries go with it).
  CleanRecord remap_markers(const std::vector<std::optional<std::size_t>>& new_index) const;

 private:
  std::uint16_t intern(std::string_view detail);

  std::vector<std::map<std::size_t, Entry>> m_by_marker;
  std::vector<std::string> m_details;
  std::size_t m_size = 0;
};

// Parses "kind:detail" (the form text() writes; "kind" alone has an empty detail). nullopt when
// the kind is unknown.
struct CleanText {
  CleanKind kind = CleanKind::none;
  std::string detail;
};
std::optional<CleanText> parse_clean_text(std::string_view text);

}  // namespace papilio

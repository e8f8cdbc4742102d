#pragma once
// Which markers the clean stage works on, found by role, and small helpers shared by its checks.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <papilio/clean/clean.hpp>
#include <papilio/core/capture.hpp>

namespace papilio::clean::detail {

// Pairs that the tracker can swap: right/left wings (one pair per surface on five-marker rigs) and
// dorsal/ventral within a wing.
struct MarkerPair {
  std::size_t first = 0;   // right wing / dorsal
  std::size_t second = 0;  // left wing / ventral
};

struct RoleSet {
  std::optional<std::size_t> thorax;
  std::vector<MarkerPair> right_left;       // (right_wing, left_wing) or per surface
  std::vector<MarkerPair> dorsal_ventral;   // per wing with both
  std::vector<std::size_t> labelled;        // every marker with a role (spike checks)
  std::vector<std::size_t> fragments;       // role other with a fragment name or listed by the user
};
RoleSet find_roles(const Capture& capture, const std::vector<std::string>& fragment_names);

// Drops what the checks cannot use, with a warning each: a labelled marker missing in every
// frame (and its pairs), and the swap and fragment checks when the wings sit on the thorax (median
// distance under 1 mm: every marker coincident). Returns false when fragments cannot be placed.
bool screen_roles(const Capture& capture, RoleSet& roles, std::vector<std::string>& warnings);

// Exchanges everything two markers hold at one frame (position, fill, error, quality) and records
// both changes (relabelled, from the other marker's name, with the input's coordinates). Returns
// how many samples changed (0-2: exchanging two missing samples changes nothing).
std::size_t exchange_samples(Capture& capture, std::size_t frame, std::size_t a, std::size_t b);

// Makes a sample missing, recording it as rejected for `reason` with its coordinates.
void reject_sample(Capture& capture, std::size_t frame, std::size_t marker, const std::string& reason);

// Appends one CleanChange per maximal run of consecutive frames in `frames` (sorted).
void add_runs(CleanReport& report, const std::string& marker, const std::vector<std::size_t>& frames, CleanKind kind,
              const std::string& detail, const std::string& evidence);

}  // namespace papilio::clean::detail

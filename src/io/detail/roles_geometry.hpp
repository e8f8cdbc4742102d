#pragma once
// Geometric role guesses for three- and five-marker butterfly captures (see io/roles.hpp).
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>

namespace papilio::io::detail {

// Assigns the roles still free on a 3- or 5-marker capture (other sizes: nothing), appending
// "role=name (geometry)" to `guesses`. Thorax: least mean squared acceleration. Wings: side of the
// flight direction. Five markers: the two closest pairs are the wings' dorsal/ventral pairs; the
// higher marker of a pair (mean z) is taken as dorsal.
void guess_by_geometry(Capture& capture, std::vector<std::string>& guesses);

// Warns when the right wing (or its dorsal/ventral markers) lies mostly left of the flight
// direction and the left wing mostly right.
void warn_if_swapped(Capture& capture);

}  // namespace papilio::io::detail

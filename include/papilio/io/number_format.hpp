#pragma once
// How the text writers (txt, QTM TSV, papilio CSV, Vicon CSV, TRC, the .fill.tsv sidecar) print
// positions and error estimates (mm): rounded to a fixed number of decimals, by default 3
// (0.001 mm, the resolution QTM writes: a 1 M-frame capture then takes 80 MB, not 170 MB), or,
// with `exact`, in the shortest form that reads back bit-identical (round trips of computed data).
// Times and rates are always written in their shortest exact form.
#include <papilio/core/expected.hpp>

namespace papilio::io {

struct NumberFormat {
  int decimals = 3;    // 0..9
  bool exact = false;  // shortest round-trip form instead
  // Fails (usage) naming --decimals when decimals is outside 0..9.
  Status validate() const;
};

// The shortest round-trip form (tests, round trips of computed data).
inline constexpr NumberFormat k_exact_numbers{3, true};

}  // namespace papilio::io

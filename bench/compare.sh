#!/usr/bin/env bash
# Times papilio and the numpy/scipy reference (bench/reference.py) as whole processes on the same
# inputs and prints the ratios and peak memory (GNU time's maximum resident set size).
#   bash bench/compare.sh [FRAMES...]     default: the shared flights, then a 1000000-frame capture
# Large captures are made with `papilio synth` (capped per file) and concatenated when needed.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
papilio=${PAPILIO:-$here/build/app/papilio}
python=/usr/bin/python3   # Debian's, with numpy and scipy
time_bin=/usr/bin/time
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
frames=("$@"); [[ ${#frames[@]} -gt 0 ]] || frames=(1000000)

# seconds and max RSS (kB) of one command: prints "SECONDS KB"
measure() {
  "$time_bin" -f '%e %M' -o "$work/time.txt" "$@" >/dev/null 2>"$work/err.txt" || { cat "$work/err.txt" >&2; return 1; }
  cat "$work/time.txt"
}

row() {  # label input
  read -r p_s p_kb < <(measure "$papilio" process "$2" -o "$work/p.txt")
  read -r r_s r_kb < <(measure "$python" "$here/bench/reference.py" "$2" "$work/r.txt")
  printf '%-26s papilio %8.2f s %8d kB   reference %8.2f s %8d kB   ratio %6.1fx\n' \
    "$1" "$p_s" "$p_kb" "$r_s" "$r_kb" "$(awk -v r="$r_s" -v p="$p_s" 'BEGIN { print r / (p + 0.005) }')"
}

for f in "$here"/../shared/data/butterfly-flights/flight*.txt; do row "$(basename "$f")" "$f"; done
for n in "${frames[@]}"; do
  big="$work/synth_$n.txt"
  chunk=1000000; made=0; : > "$big"   # 1e6 frames = 500 s at 2000 Hz (synth caps a file at 600 s)
  while (( made < n )); do
    take=$(( n - made < chunk ? n - made : chunk ))
    "$papilio" synth -o "$work/chunk.txt" --rate 2000 --duration-s "$(( take / 2000 ))" --seed $(( made + 1 )) >/dev/null 2>&1
    if (( made == 0 )); then cat "$work/chunk.txt"; else grep -v "^#" "$work/chunk.txt"; fi >> "$big"
    made=$(( made + take ))
  done
  row "synthetic $n frames" "$big"
done

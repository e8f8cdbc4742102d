#!/usr/bin/env bash
# Times papilio and the numpy/scipy reference (bench/reference.py) as whole processes on the same
# inputs, in the same run, and prints the ratios the README reports (issue 8's targets):
#   whole    reference wall time / papilio wall time (target >= 20x on 1M and 10M frames)
#   stages   fill + smooth, I/O excluded, from both programs' own stage timings (target >= 50x)
#   savgol   the smoothing stage alone (target >= 5x)
#   parse    papilio's read stage in MB/s of input text (target >= 200 MB/s)
#   rss      papilio's peak resident memory / the capture's size in doubles (target <= 3x)
# and, for each synthetic input, the I/O floor: papilio reading and writing the same files with
# nothing done between (process --no-clean --no-fill --no-smooth), and papilio's time over it.
# Usage: bash bench/compare.sh [FRAMES...]   default: the shared flights, then 1000000 frames.
# Large captures are made with `papilio synth` at 500 Hz, the rate of the paper's captures, in pieces
# of 250k frames (500 s; synth caps a file at 600 s) with different seeds, concatenated. Each
# synthetic input is run twice: the default fill, and `--method paper`, the fill the reference has.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
papilio=${PAPILIO:-$here/build/app/papilio}
python=/usr/bin/python3   # Debian's, with numpy and scipy
time_bin=/usr/bin/time
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
frames=("$@"); [[ ${#frames[@]} -gt 0 ]] || frames=(1000000)

# Runs a command under GNU time; leaves "SECONDS KB" in $work/time.txt and its stderr in $work/err.txt.
measure() {
  "$time_bin" -f '%e %M' -o "$work/time.txt" "$@" >/dev/null 2>"$work/err.txt" || { cat "$work/err.txt" >&2; return 1; }
}

# The last JSON line of a program's stderr (its stage timings).
stage_json() { grep '^{' "$work/err.txt" | tail -1; }

row() {  # label input frames [papilio process options...]
  local label=$1 input=$2 n=$3; shift 3
  measure "$papilio" process "$input" -o "$work/p.txt" --timings "$@"
  read -r p_s p_kb < "$work/time.txt"; p_json=$(stage_json)
  if [[ ${ref_input:-} != "$input" ]]; then  # the reference once per input
    measure "$python" "$here/bench/reference.py" "$input" "$work/r.txt"
    read -r r_s r_kb < "$work/time.txt"; r_json=$(stage_json); ref_input=$input
  fi
  "$python" - "$label" "$input" "$n" "$p_s" "$p_kb" "$r_s" "$r_kb" "$p_json" "$r_json" <<'EOF'
import json, os, sys
label, path, frames, p_s, p_kb, r_s, r_kb, p_json, r_json = sys.argv[1:]
p, r = json.loads(p_json), json.loads(r_json)
p_s, r_s, frames = float(p_s), float(r_s), int(frames)
capture_kb = frames * 3 * 3 * 8 / 1024  # thorax + two wings, xyz doubles
tiny = 1e-4  # below the clock's resolution: report the ratio against 0.1 ms
ratio = lambda ref, ours: ref / max(ours, tiny)
mb = os.path.getsize(path) / 1e6
print(f"{label:<22} whole {p_s:7.2f} s vs {r_s:7.2f} s = {ratio(r_s, p_s):6.1f}x | "
      f"stages {p['fill_s'] + p['smooth_s']:7.3f} s vs {r['fill_s'] + r['smooth_s']:7.3f} s = "
      f"{ratio(r['fill_s'] + r['smooth_s'], p['fill_s'] + p['smooth_s']):6.1f}x | "
      f"savgol {ratio(r['smooth_s'], p['smooth_s']):6.1f}x | parse {mb / max(p['read_s'], tiny):6.0f} MB/s | "
      f"rss {float(p_kb) / capture_kb:5.2f}x ({int(p_kb) // 1024} MB)")
EOF
}

for f in "$here"/../shared/data/butterfly-flights/flight*.txt; do
  row "$(basename "$f")" "$f" "$(grep -vc '^#' "$f")"
done
for n in "${frames[@]}"; do
  big="$work/synth_$n.txt"
  chunk=250000; made=0; : > "$big"
  while (( made < n )); do
    take=$(( n - made < chunk ? n - made : chunk ))
    "$papilio" synth -o "$work/chunk.txt" --rate 500 --duration-s "$(( take / 500 ))" --seed $(( made / chunk + 1 )) >/dev/null 2>&1
    if (( made == 0 )); then cat "$work/chunk.txt"; else grep -v "^#" "$work/chunk.txt"; fi >> "$big"
    made=$(( made + take ))
  done
  rm -f "$work/chunk.txt" "$work/chunk.truth.txt"
  row "synthetic $n frames" "$big" "$n"
  full_s=$p_s
  measure "$papilio" process "$big" -o "$work/p.txt" --no-clean --no-fill --no-smooth
  read -r floor_s _ < "$work/time.txt"
  "$python" -c "import sys; f, p = map(float, sys.argv[1:]); print(f'  io floor (read + write, nothing between) {f:.2f} s; papilio over it {p - f:.2f} s ({p / max(f, 1e-4):.1f}x the floor)')" "$floor_s" "$full_s"
  # The same input with the paper's method, the fill the reference implements: the stages compared
  # like for like (the default papilio fill does about 20 predictions per gap; docs/performance.md).
  row "  --method paper" "$big" "$n" --method paper
done

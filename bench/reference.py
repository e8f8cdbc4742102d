#!/usr/bin/python3
"""Reference implementation of papilio's default pipeline with numpy/scipy, for timing only.

Usage: /usr/bin/python3 bench/reference.py IN.txt OUT.txt [--window 19] [--order 13] [--step 8]

IN.txt: papilio text capture (9 columns: thorax, right wing, left wing xyz in mm; NaN missing).
The stages mirror papilio process with no flags (Chen et al. 2022, Section 4.1-4.2):
  1. thorax gaps: scipy CubicSpline per coordinate through the known frames (interior gaps only);
  2. frames with both wings missing: CubicSpline per coordinate, as the thorax;
  3. one wing missing: mirrored from the other through the actual-posture plane, the plane through
     the thorax containing the body axis r_t(i+m) - r_t(i) and rotated from the vertical reference
     plane by the roll angle, which is linearly interpolated over the frames where it is unknown;
  4. Savitzky-Golay (scipy.signal.savgol_filter, window n, order k) on every finite run >= n.
Prints the stage times (read, fill, smooth, write) in seconds on stderr as JSON.
Debian's /usr/bin/python3 has numpy and scipy (python3-scipy); a pyenv python3 may not.
"""
import json
import sys
import time

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.signal import savgol_filter


def spline_fill(col):
    known = np.flatnonzero(np.isfinite(col))
    if known.size < 2:
        return col
    missing = np.flatnonzero(~np.isfinite(col))
    missing = missing[(missing > known[0]) & (missing < known[-1])]
    if missing.size:
        col[missing] = CubicSpline(known, col[known])(missing)
    return col


def body_axes(thorax, step):
    axis = np.full_like(thorax, np.nan)
    axis[:-step] = thorax[step:] - thorax[:-step]
    axis[-step:] = axis[-step - 1] if len(axis) > step else np.nan
    return axis


def unit(v):
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def mirror_fill(t, r, lw, step):
    axis = unit(body_axes(t, step))
    up = np.array([0.0, 0.0, 1.0])
    n_zero = unit(np.cross(axis, up))
    mid = (r + lw) / 2 - t
    n_act = unit(np.cross(axis, mid))
    flip = np.sum(n_act * n_zero, axis=1) < 0
    n_act[flip] *= -1
    phi = np.arctan2(np.sum(np.cross(n_zero, n_act) * axis, axis=1), np.sum(n_zero * n_act, axis=1))
    ok = np.isfinite(phi)
    if ok.sum() < 1:
        return
    idx = np.arange(len(phi))
    phi = np.interp(idx, idx[ok], phi[ok])
    c, s = np.cos(phi)[:, None], np.sin(phi)[:, None]
    kxn = np.cross(axis, n_zero)
    normal = n_zero * c + kxn * s + axis * np.sum(axis * n_zero, axis=1, keepdims=True) * (1 - c)
    for src, dst in ((lw, r), (r, lw)):
        need = ~np.isfinite(dst[:, 0]) & np.isfinite(src[:, 0])
        d = np.sum((src[need] - t[need]) * normal[need], axis=1, keepdims=True)
        dst[need] = src[need] - 2 * d * normal[need]


def smooth(data, window, order):
    out = data.copy()
    for j in range(data.shape[1]):
        finite = np.isfinite(data[:, j]).astype(np.int8)
        edges = np.flatnonzero(np.diff(np.concatenate(([0], finite, [0]))))
        for a, b in zip(edges[::2], edges[1::2]):
            if b - a >= window:
                out[a:b, j] = savgol_filter(data[a:b, j], window, order)
    return out


def main(argv):
    args = {"--window": 19, "--order": 13, "--step": 8}
    files = []
    it = iter(argv)
    for a in it:
        if a in args:
            args[a] = int(next(it))
        else:
            files.append(a)
    src, dst = files
    times = {}
    t0 = time.perf_counter()
    data = np.loadtxt(src, dtype=np.float64, ndmin=2)
    times["read_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    for j in range(3):
        spline_fill(data[:, j])
    both = ~np.isfinite(data[:, 3]) & ~np.isfinite(data[:, 6])
    wings = data[:, 3:9].copy()
    for j in range(6):
        spline_fill(wings[:, j])
    data[both, 3:9] = wings[both]
    t, r, lw = data[:, 0:3], data[:, 3:6], data[:, 6:9]
    mirror_fill(t, r, lw, args["--step"])
    times["fill_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    data = smooth(data, args["--window"], args["--order"])
    times["smooth_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    np.savetxt(dst, data, fmt="%.17g", delimiter="\t")
    times["write_s"] = time.perf_counter() - t0
    print(json.dumps(times), file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])

#!/usr/bin/python3
"""papilio in Python against numpy and pandas, measured in one run (issue 16's speed targets):

  read     papilio.read of a text capture (1 M frames, 9 columns, 4 decimals, ~80 MB) against
           numpy.loadtxt and pandas.read_csv(engine="c"), best of 3 runs each (target >= 3x both);
  views    Capture.positions asked twice is the same memory (no copy);
  threads  two threads processing two captures against one thread processing both (target 1.6x).

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_read.py [FRAMES] [--keep FILE]
The capture is written once into a temporary folder (seeded: the same bytes every run)."""
import argparse
import os
import pathlib
import tempfile
import threading
import time

import numpy as np
import pandas

import papilio


def write_capture(path, n_frames):
    """Three markers circling at 10-12 Hz with 0.3 mm noise, in mm with 4 decimals (seed 1)."""
    t = np.arange(n_frames) / 500.0
    rng = np.random.default_rng(1)
    columns = [100 * (m + 1) * np.sin(2 * np.pi * (10 + a) * t + m) + 50 * a + rng.normal(0, 0.3, n_frames)
               for m in range(3) for a in range(3)]
    np.savetxt(path, np.column_stack(columns), fmt="%.4f", delimiter=" ")


def best_of(runs, work):
    """Best wall time of `runs` runs, and the CPU time (every thread) of that run."""
    best = (float("inf"), 0.0)
    for _ in range(runs):
        wall, cpu = time.perf_counter(), time.process_time()
        work()
        best = min(best, (time.perf_counter() - wall, time.process_time() - cpu))
    return best


def read_ratios(path):
    (ours, ours_cpu) = best_of(3, lambda: papilio.read(path))
    (loadtxt, loadtxt_cpu) = best_of(3, lambda: np.loadtxt(path))
    (pandas_c, pandas_cpu) = best_of(3, lambda: pandas.read_csv(path, sep=" ", header=None, engine="c"))
    same = np.array_equal(papilio.read(path).positions.reshape(-1, 9), np.loadtxt(path))
    mb = os.path.getsize(path) / 1e6
    print(f"read {mb:.0f} MB (wall, best of 3; CPU of that run): papilio {ours:.3f} s ({ours_cpu:.3f} s CPU), "
          f"numpy.loadtxt {loadtxt:.3f} s ({loadtxt_cpu:.3f}), pandas.read_csv(engine='c') {pandas_c:.3f} s "
          f"({pandas_cpu:.3f}); identical values: {same}")
    print(f"  papilio vs loadtxt {loadtxt / ours:.2f}x, vs pandas {pandas_c / ours:.2f}x (target >= 3x both); "
          f"CPU {loadtxt_cpu / ours_cpu:.2f}x, {pandas_cpu / ours_cpu:.2f}x")


def view_check(path):
    capture = papilio.read(path)
    a, b = capture.positions, capture.positions
    print(f"positions twice: same memory {a.__array_interface__['data'][0] == b.__array_interface__['data'][0]}, "
          f"np.shares_memory {np.shares_memory(a, b)}, owns data {a.flags.owndata}")


def thread_ratio():
    capture, _ = papilio.synth(seed=11, duration_s=200)
    captures = [capture, capture.copy()]

    def serial():
        for c in captures:
            papilio.process(c, threads=1)

    def parallel():
        workers = [threading.Thread(target=papilio.process, args=(c,), kwargs={"threads": 1}) for c in captures]
        for w in workers:
            w.start()
        for w in workers:
            w.join()

    one, two = best_of(3, serial)[0], best_of(3, parallel)[0]
    print(f"process two 100,000-frame captures: one thread {one:.3f} s, two threads {two:.3f} s = "
          f"{one / two:.2f}x (target >= 1.6x)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("frames", type=int, nargs="?", default=1_000_000)
    parser.add_argument("--keep", type=pathlib.Path, help="write the capture here and keep it")
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    with tempfile.TemporaryDirectory() as tmp:
        path = args.keep or pathlib.Path(tmp) / "capture.txt"
        if not path.exists():
            write_capture(path, args.frames)
        read_ratios(path)
        view_check(path)
    thread_ratio()


if __name__ == "__main__":
    main()

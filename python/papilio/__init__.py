"""papilio for Python: read, fill, smooth, measure, report and export motion captures of flying
butterflies with papilio's C++ library (the same code and numbers as the `papilio` command line).

    import papilio
    capture = papilio.read("flight05.txt")            # any format papilio reads
    result = papilio.process(capture)                 # clean, fill the gaps, smooth (papilio process)
    result.capture.positions                          # numpy (frames, markers, 3), mm, NaN missing
    papilio.analyze(result.capture)["velocity_m_s"]   # papilio analyze --json, this flight's entry

Everything is computed in the extension module papilio._papilio; this file only re-exports it and
adds Capture.to_pandas (a DataFrame view of the positions).
"""
from ._papilio import (  # noqa: F401  (the public API)
    Capture,
    CleanKind,
    DataError,
    Error,
    FileError,
    FillMethod,
    ProcessResult,
    UsageError,
    __version__,
    analyze,
    bench_fill,
    clean,
    export,
    figures,
    inspect,
    process,
    read,
    report,
    synth,
    table2,
    tune,
    write,
)

__all__ = [
    "Capture", "CleanKind", "DataError", "Error", "FileError", "FillMethod", "ProcessResult", "UsageError",
    "analyze", "bench_fill", "clean", "export", "figures", "inspect", "process", "read", "report", "synth",
    "table2", "tune", "write",
]


def _to_pandas(self):
    """The positions as a pandas DataFrame: columns (marker, x/y/z) in mm, index time_s.

    Needs pandas (Debian: python3-pandas)."""
    try:
        import pandas
    except ImportError as e:  # pragma: no cover - pandas is a test dependency
        raise ImportError("Capture.to_pandas() needs pandas (Debian package python3-pandas)") from e
    columns = pandas.MultiIndex.from_product([self.markers, ["x", "y", "z"]], names=["marker", "axis"])
    rows = self.positions.reshape(self.n_frames, 3 * self.n_markers)
    return pandas.DataFrame(rows, index=pandas.Index(self.times_s, name="time_s"), columns=columns)


Capture.to_pandas = _to_pandas

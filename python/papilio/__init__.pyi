# Type stubs of the papilio package (the extension module papilio._papilio and Capture.to_pandas).
# python/tests/test_api.py checks that every public name here exists in the module and back.
import enum
import os
from typing import Any, Sequence, overload

import numpy as np
import numpy.typing as npt

__version__: str

_Path = str | os.PathLike[str]

class Error(Exception):
    """Any error papilio reports; str(e) is the CLI's message."""

class DataError(Error, ValueError):
    """The input's content is wrong (columns, numbers, rate, an all-missing marker)."""

class UsageError(Error, ValueError):
    """An option or argument is invalid."""

class FileError(Error, OSError):
    """A file could not be opened, read or written."""

class FillMethod(enum.IntEnum):
    measured = 0
    missing = 1
    spline = 2
    symmetry = 3
    extrapolated = 4
    dorsal_ventral = 5
    dorsal_only = 6
    ventral_only = 7
    xgboost = 8
    model = 9

class CleanKind(enum.IntEnum):
    none = 0
    relabelled = 1
    rejected = 2
    fragment = 3
    moved = 4

class Capture:
    """Frames x markers x xyz in mm (NaN missing) with names, roles, rate, fill record, metadata."""
    @property
    def positions(self) -> npt.NDArray[np.float64]: ...  # (frames, markers, 3), read-only view
    @property
    def fill_method(self) -> npt.NDArray[np.uint8]: ...  # (frames, markers), FillMethod values
    @property
    def error_mm(self) -> npt.NDArray[np.float32]: ...  # (frames, markers), NaN = no estimate
    @property
    def clean_kind(self) -> npt.NDArray[np.uint8]: ...  # (frames, markers), CleanKind values
    @property
    def clean_record(self) -> list[dict[str, Any]]: ...  # frame, marker, kind, detail, raw_mm
    def trajectory(self, name: str) -> npt.NDArray[np.float64]: ...  # (frames, 3), by name or role
    @property
    def markers(self) -> list[str]: ...
    @property
    def roles(self) -> list[str]: ...
    @property
    def rate_hz(self) -> float: ...
    @property
    def n_frames(self) -> int: ...
    @property
    def n_markers(self) -> int: ...
    @property
    def duration_s(self) -> float: ...
    @property
    def times_s(self) -> npt.NDArray[np.float64]: ...
    @property
    def metadata(self) -> dict[str, str]: ...
    @property
    def warnings(self) -> list[str]: ...
    def copy(self) -> Capture: ...
    def to_pandas(self) -> Any: ...  # pandas.DataFrame, columns (marker, axis), index time_s
    def __len__(self) -> int: ...
    def _repr_html_(self) -> str: ...
    @staticmethod
    def from_array(positions: npt.ArrayLike, *, rate_hz: float, markers: Sequence[str] | None = None,
                   roles: Sequence[str] | None = None, source: str = "array") -> Capture: ...

class ProcessResult:
    @property
    def capture(self) -> Capture: ...
    @property
    def summary(self) -> dict[str, Any]: ...  # `papilio process --json`
    @property
    def notes(self) -> list[str]: ...
    @property
    def text(self) -> str: ...

def read(path: _Path, *, format: str | None = ..., rate_hz: float | None = ..., up_axis: str | None = ...,
         units: str | None = ..., layout: _Path | None = ..., guess_roles: bool = ...,
         markers_map: _Path | None = ..., roles: dict[str, str] = ..., thorax: str = ..., right_wing: str = ...,
         left_wing: str = ..., right_wing_dorsal: str = ..., right_wing_ventral: str = ...,
         left_wing_dorsal: str = ..., left_wing_ventral: str = ...) -> Capture: ...
def clean(capture: Capture, *, swaps: bool = ..., spikes: bool = ..., fragments: bool = ...,
          fragment_names: Sequence[str] = ..., axis_step_frames: int = ..., spike_floor_mm: float = ...,
          spike_threshold: float = ..., distance_floor_mm: float = ..., distance_threshold: float = ...,
          switch_cost: float = ...) -> tuple[Capture, dict[str, Any]]: ...
def write(capture: Capture, path: _Path, *, format: str | None = None, decimals: int = 3, exact: bool = False) -> None: ...
def inspect(capture: Capture) -> dict[str, Any]: ...
def process(capture: Capture, *, method: str | None = None, step_m: int | None = None,
            sg_window: int | None = None, sg_order: int | None = None, max_gap_frames: int | None = None,
            clean: bool | dict[str, Any] | None = None, smooth: bool = True, extrapolate: bool = False, params: _Path | None = None,
            threads: int = 0, hankel: bool | None = None) -> ProcessResult: ...
@overload
def analyze(captures: Capture, *, file: str | None = None, body_axis_step: int | None = None,
            trend_degree: int | None = None, min_wingbeats: float | None = None) -> dict[str, Any]: ...
@overload
def analyze(captures: Sequence[Capture], *, file: Sequence[str] | None = None, body_axis_step: int | None = None,
            trend_degree: int | None = None, min_wingbeats: float | None = None) -> dict[str, Any]: ...
def table2(captures: Capture | Sequence[Capture], *, file: str | Sequence[str] | None = None) -> str: ...
def figures(capture: Capture, *, file: str | None = None) -> dict[str, dict[str, Any]]: ...
def synth(*, seed: int = ..., duration_s: float = ..., rate_hz: float = ..., missing_fraction: float = ...,
          asymmetry: str = ..., markers: int = ..., noise_mm: float = ..., flap_frequency_hz: float = ...,
          flap_amplitude_deg: float = ..., flap_mean_deg: float = ..., speed_m_s: float = ...,
          undulation_amplitude_mm: float = ..., wing_distance_mm: float = ...,
          dorsal_ventral_offset_mm: float = ..., body_axis_step_frames: int = ...,
          is_ends_measured: bool = ...) -> tuple[Capture, Capture]: ...
def bench_fill(flights: Sequence[_Path | Capture], *, protocol: str = "random30", seeds: int = 5,
               first_seed: int = 1, methods: Sequence[str] = ..., step_m: int = 8, sg_window: int = 19,
               sg_order: int = 13, smooth: bool = True, threads: int = 0, **read_options: Any) -> dict[str, Any]: ...
def tune(flights: Sequence[_Path | Capture], *, method: str = "paper", search: str = "grid",
         protocol: str = "random30", seeds: int = 5, first_seed: int = 1, groups: _Path | None = None,
         threads: int = 0, **read_options: Any) -> dict[str, Any]: ...
def report(capture: Capture, *, raw: Capture | None = None, process: bool = False, file: str | None = None) -> str: ...
def export(capture: Capture, path: _Path, *, fps: float = 0.0, step_frames: int = 8,
           process: bool = False) -> dict[str, Any]: ...

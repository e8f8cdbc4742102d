"""papilio.Capture: zero-copy views of the capture's memory, from_array, pandas, repr."""
import gc

import numpy as np
import pytest

import papilio


def data_pointer(array):
    return array.__array_interface__["data"][0]


def test_positions_twice_is_the_same_memory(flights):
    capture = papilio.read(flights[1])
    first, second = capture.positions, capture.positions
    assert data_pointer(first) == data_pointer(second)
    assert np.shares_memory(first, second)
    assert first.dtype == np.float64 and first.shape == (capture.n_frames, 3, 3)


def test_positions_are_the_series_major_storage_without_a_copy(flights):
    capture = papilio.read(flights[1])
    p = capture.positions
    n = capture.n_frames
    assert p.strides == (8, 3 * n * 8, n * 8)  # [(marker * 3 + axis) * n_frames + frame]
    assert not p.flags.owndata and not p.flags.writeable
    assert data_pointer(capture.trajectory("right_wing")) == data_pointer(p) + 3 * n * 8
    assert data_pointer(capture.trajectory("left_wing")[:, 2]) == data_pointer(p[:, 2, 2])
    assert np.shares_memory(capture.fill_method, capture.fill_method)
    assert np.shares_memory(capture.error_mm, capture.error_mm)


def test_views_keep_the_capture_alive(flights):
    positions = papilio.read(flights[1]).positions
    gc.collect()
    expected = np.loadtxt(flights[1])
    np.testing.assert_array_equal(positions.reshape(-1, 9), expected)


def test_views_are_read_only(flights):
    capture = papilio.read(flights[1])
    with pytest.raises(ValueError, match="read-only"):
        capture.positions[0, 0, 0] = 1.0


def test_from_array_round_trips_and_guesses_roles_by_name(flights):
    original = papilio.read(flights[2])
    built = papilio.Capture.from_array(original.positions.copy(), rate_hz=500, markers=original.markers)
    np.testing.assert_array_equal(built.positions, original.positions)
    assert built.roles == original.roles
    assert built.metadata["format"] == "array"
    analyzed = papilio.analyze(built, file=str(flights[2]))
    assert analyzed == papilio.analyze(original)


def test_from_array_takes_explicit_roles_and_default_names():
    rng = np.random.default_rng(3)
    c = papilio.Capture.from_array(rng.normal(size=(20, 2, 3)), rate_hz=100, roles=["thorax", "other"])
    assert c.markers == ["marker1", "marker2"] and c.roles == ["thorax", "other"]
    assert c.positions.flags.c_contiguous is False  # the capture's own layout, not the input's


def test_from_array_partial_nan_becomes_missing_with_a_warning():
    p = np.ones((5, 1, 3))
    p[2, 0, 1] = np.nan
    c = papilio.Capture.from_array(p, rate_hz=100, roles=["other"])
    assert np.isnan(c.positions[2, 0]).all()
    assert c.fill_method[2, 0] == papilio.FillMethod.missing
    assert any("only some of x, y, z" in w for w in c.warnings)


@pytest.mark.parametrize("shape", [(10, 3), (10, 3, 2), (10, 1, 3, 1)])
def test_from_array_wrong_shape_is_a_value_error(shape):
    with pytest.raises(ValueError, match="shape"):
        papilio.Capture.from_array(np.zeros(shape), rate_hz=100)


def test_from_array_wrong_dtype_is_a_type_error():
    with pytest.raises(TypeError, match="dtype"):
        papilio.Capture.from_array(np.full((4, 1, 3), "a"), rate_hz=100)
    with pytest.raises(TypeError):
        papilio.Capture.from_array(np.zeros((4, 1, 3), dtype=complex), rate_hz=100)


def test_from_array_accepts_integers_and_float32():
    c = papilio.Capture.from_array(np.arange(12, dtype=np.int32).reshape(4, 1, 3), rate_hz=100, roles=["other"])
    assert c.positions[3, 0, 2] == 11.0
    f = papilio.Capture.from_array(np.zeros((4, 1, 3), dtype=np.float32), rate_hz=100, roles=["other"])
    assert f.positions.dtype == np.float64


@pytest.mark.parametrize("rate", [float("nan"), 0.0, -5.0, float("inf")])
def test_from_array_bad_rate_is_a_value_error(rate):
    with pytest.raises(ValueError, match="rate"):
        papilio.Capture.from_array(np.zeros((4, 1, 3)), rate_hz=rate)


def test_from_array_refuses_inf_naming_frame_and_marker():
    p = np.zeros((4, 1, 3))
    p[2, 0, 0] = np.inf
    with pytest.raises(papilio.DataError, match="frame 3: marker 'marker1'"):
        papilio.Capture.from_array(p, rate_hz=100)


def test_from_array_names_and_roles_must_fit():
    with pytest.raises(papilio.UsageError, match="2 marker names for 1 markers"):
        papilio.Capture.from_array(np.zeros((4, 1, 3)), rate_hz=100, markers=["a", "b"])
    with pytest.raises(papilio.UsageError, match="unknown role 'wing'"):
        papilio.Capture.from_array(np.zeros((4, 1, 3)), rate_hz=100, roles=["wing"])


def test_fill_method_enum_compares_with_the_array(flights):
    processed = papilio.process(papilio.read(flights[5]), method="spline").capture
    right = processed.markers.index("right_wing")
    assert papilio.FillMethod(processed.fill_method[-1, right]) is papilio.FillMethod.missing  # end gap kept
    assert int(papilio.FillMethod.spline) == 2
    assert [m.name for m in papilio.FillMethod][:3] == ["measured", "missing", "spline"]


def test_to_pandas_has_marker_axis_columns_and_time_index(flights):
    import pandas

    capture = papilio.read(flights[0])
    frame = capture.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert frame.shape == (capture.n_frames, 9)
    assert list(frame.columns[:3]) == [("thorax", "x"), ("thorax", "y"), ("thorax", "z")]
    assert frame.index.name == "time_s" and frame.index[1] == pytest.approx(1 / 500)
    np.testing.assert_array_equal(frame[("left_wing", "z")].to_numpy(), capture.positions[:, 2, 2])


def test_repr_and_html_summarise(flights):
    capture = papilio.read(flights[4])
    text = repr(capture)
    assert "233 frames at 500 Hz" in text and "3 markers" in text
    html = capture._repr_html_()
    assert "<table>" in html and "right_wing" in html


def test_html_escapes_marker_names():
    c = papilio.Capture.from_array(np.zeros((3, 1, 3)), rate_hz=10, markers=["<b>x</b>"], roles=["other"])
    assert "&lt;b&gt;x&lt;/b&gt;" in c._repr_html_()


def test_copy_is_independent_memory(flights):
    capture = papilio.read(flights[0])
    copy = capture.copy()
    assert not np.shares_memory(copy.positions, capture.positions)
    np.testing.assert_array_equal(copy.positions, capture.positions)

"""papilio.read / write / inspect: every format, the reading options, and the errors (the CLI's
messages, as papilio.Error subclasses)."""
import numpy as np
import pytest

import papilio


def test_read_txt_matches_the_file(flights):
    capture = papilio.read(flights[4])
    expected = np.loadtxt(flights[4])
    assert capture.positions.shape == (expected.shape[0], 3, 3)
    np.testing.assert_array_equal(capture.positions.reshape(len(capture), 9), expected)
    assert capture.markers == ["thorax", "right_wing", "left_wing"]
    assert capture.roles == ["thorax", "right_wing", "left_wing"]
    assert capture.rate_hz == 500
    assert capture.metadata["format"] == "txt"
    assert capture.metadata["source"] == str(flights[4])


def test_missing_samples_are_nan_and_marked_missing(flights):
    capture = papilio.read(flights[5])  # flight06: the right wing is NaN in its last 11 frames
    right = capture.markers.index("right_wing")
    missing = np.isnan(capture.positions[:, right, 0])
    assert missing.sum() == 11 and missing[-11:].all()
    assert (capture.fill_method[missing, right] == papilio.FillMethod.missing).all()
    assert (capture.fill_method[~missing, right] == papilio.FillMethod.measured).all()


@pytest.mark.parametrize("relative", [
    "c3d/c3d.org/sample01/Eb015pi.c3d",
    "trc/opensim-core/dataWithBlanksForMissingMarkers.trc",
    "csv/vicon-nexus/pyomeca_markers.csv",
])
def test_every_format_reads_as_the_cli_inspects_it(shared, cli, relative):
    capture = papilio.read(shared / relative, guess_roles=False)
    expected = cli.json("inspect", shared / relative, "--no-guess-roles")
    assert papilio.inspect(capture) == expected
    assert capture.n_frames == expected["frames"]
    missing = np.isnan(capture.positions[:, :, 0]).sum(axis=0)
    assert list(missing) == [m["missing_frames"] for m in expected["markers"]]


def test_all_six_c3d_encodings_give_the_same_points(shared):
    folder = shared / "c3d/c3d.org/sample01"
    first = papilio.read(folder / "Eb015pi.c3d", guess_roles=False).positions
    for name in ["Eb015pr.c3d", "Eb015vi.c3d", "Eb015vr.c3d", "Eb015si.c3d", "Eb015sr.c3d"]:
        other = papilio.read(folder / name, guess_roles=False).positions
        np.testing.assert_allclose(other, first, atol=0.1, equal_nan=True)  # integer files are scaled


def test_reading_options_are_the_clis(flights, tmp_path):
    capture = papilio.read(flights[0], rate_hz=250, format="txt")
    assert capture.rate_hz == 250
    assert capture.duration_s == pytest.approx(capture.n_frames / 250)
    renamed = papilio.read(flights[0], roles={"thorax": "left_wing", "left_wing": "thorax"})
    assert renamed.roles == ["left_wing", "right_wing", "thorax"]
    mapped = tmp_path / "map.json"
    mapped.write_text('{"thorax": "left_wing", "left_wing": "thorax"}')
    assert papilio.read(flights[0], markers_map=mapped, thorax="thorax", left_wing="left_wing").roles == \
        ["thorax", "right_wing", "left_wing"]  # the role keywords win over the map file, as the CLI's flags


def test_write_then_read_keeps_positions_and_fill_record(flights, tmp_path):
    processed = papilio.process(papilio.read(flights[5]), method="spline").capture
    for suffix in [".txt", ".csv", ".tsv", ".trc", ".c3d"]:
        out = tmp_path / f"out{suffix}"
        papilio.write(processed, out, exact=True)
        back = papilio.read(out)
        tolerance = 1e-3 if suffix == ".c3d" else 1e-9  # C3D stores float32
        np.testing.assert_allclose(back.positions, processed.positions, atol=tolerance, equal_nan=True)
        np.testing.assert_array_equal(back.fill_method, processed.fill_method)


def test_write_rounds_text_to_the_cli_default_and_decimals(flights, tmp_path):
    processed = papilio.process(papilio.read(flights[5]), method="spline").capture
    papilio.write(processed, tmp_path / "default.txt")
    papilio.write(processed, tmp_path / "one.txt", decimals=1)
    filled = np.isfinite(processed.positions)
    default, one = papilio.read(tmp_path / "default.txt"), papilio.read(tmp_path / "one.txt")
    assert np.max(np.abs(default.positions - processed.positions)[filled]) <= 5e-4 + 1e-9
    assert np.max(np.abs(one.positions - processed.positions)[filled]) > 5e-4  # coarser: rounding happened
    assert np.max(np.abs(one.positions - processed.positions)[filled]) <= 0.05 + 1e-9
    with pytest.raises(papilio.UsageError, match="--decimals"):
        papilio.write(processed, tmp_path / "bad.txt", decimals=12)


def cli_message(cli, *args):
    done = cli.run(*args, check=False)
    assert done.returncode != 0
    return done.stderr.strip().splitlines()[-1].removeprefix("papilio: ")


def test_missing_file_is_a_file_error_with_the_clis_message(cli, tmp_path):
    path = tmp_path / "absent.txt"
    with pytest.raises(papilio.FileError) as raised:
        papilio.read(path)
    assert isinstance(raised.value, OSError) and isinstance(raised.value, papilio.Error)
    assert str(raised.value) == cli_message(cli, "inspect", path)


def test_bad_content_is_a_data_error_naming_the_line(cli, tmp_path):
    path = tmp_path / "bad.txt"
    path.write_text("1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8\n")
    with pytest.raises(papilio.DataError) as raised:
        papilio.read(path)
    assert isinstance(raised.value, ValueError)
    assert "line 2" in str(raised.value)
    assert str(raised.value) == cli_message(cli, "inspect", path)


def test_unknown_format_is_a_usage_error(cli, flights):
    with pytest.raises(papilio.UsageError) as raised:
        papilio.read(flights[0], format="xls")
    assert str(raised.value) == cli_message(cli, "inspect", flights[0], "--format", "xls")


def test_nan_rate_is_a_value_error(flights):
    with pytest.raises(ValueError, match="rate"):
        papilio.read(flights[0], rate_hz=float("nan"))


def test_unknown_keyword_and_wrong_type_are_type_errors(flights):
    with pytest.raises(TypeError, match="unexpected keyword argument 'rate'"):
        papilio.read(flights[0], rate=250)
    with pytest.raises(TypeError, match="rate_hz= must be float"):
        papilio.read(flights[0], rate_hz="fast")


def test_writing_a_capture_the_format_cannot_hold_fails(tmp_path):
    capture = papilio.Capture.from_array(np.zeros((4, 2, 3)), rate_hz=100)
    with pytest.raises(papilio.DataError, match="txt"):
        papilio.write(capture, tmp_path / "two.txt")

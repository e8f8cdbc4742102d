"""papilio.process: the positions, fill record and summary of `papilio process` on the same input."""
import json

import numpy as np
import pytest

import papilio


@pytest.fixture(scope="module")
def gappy(cli, tmp_path_factory):
    """A synthetic capture with gaps (79% of frames miss a marker), written by the CLI."""
    path = tmp_path_factory.mktemp("gappy") / "raw.txt"
    cli.run("synth", "-o", path, "--seed", 3)
    return path


@pytest.mark.parametrize("options", [
    [],
    ["--method", "paper"],
    ["--method", "spline", "--no-smooth"],
    ["--no-hankel"],
    ["--method", "paper", "--step-m", "6", "--sg-window", "11", "--sg-order", "5", "--extrapolate"],
])
def test_process_gives_the_clis_positions_record_and_summary(cli, gappy, tmp_path, options):
    out = tmp_path / "out.txt"
    summary = json.loads(cli.run("process", gappy, "-o", out, "--exact", *options, "--json", "-").stdout)
    keywords = {"method": None, "step_m": None, "sg_window": None, "sg_order": None}
    flags = iter(options)
    for flag in flags:
        if flag == "--no-smooth":
            keywords["smooth"] = False
        elif flag == "--extrapolate":
            keywords["extrapolate"] = True
        elif flag == "--no-hankel":
            keywords["hankel"] = False
        else:
            keywords[flag[2:].replace("-", "_")] = next(flags) if flag == "--method" else int(next(flags))
    result = papilio.process(papilio.read(gappy), **keywords)
    assert result.summary == summary
    cli_capture = papilio.read(out)  # txt keeps every double exactly; the sidecar the fill record
    np.testing.assert_array_equal(result.capture.positions, cli_capture.positions)
    np.testing.assert_array_equal(result.capture.fill_method, cli_capture.fill_method)
    np.testing.assert_array_equal(result.capture.error_mm, cli_capture.error_mm)


def test_process_leaves_the_input_alone(gappy):
    raw = papilio.read(gappy)
    before = raw.positions.copy()
    result = papilio.process(raw)
    np.testing.assert_array_equal(raw.positions, before)
    assert np.isnan(before).any() and not np.isnan(result.capture.positions).all()
    assert (result.capture.fill_method == papilio.FillMethod.model).any()
    assert result.capture.metadata["method"] == "papilio"
    assert "marker" in result.text and "still missing" in result.text


def test_params_file_then_keywords(cli, gappy, tmp_path):
    params = tmp_path / "params.json"
    params.write_text('{"method": "paper", "sg_window": 9, "sg_order": 3}')
    result = papilio.process(papilio.read(gappy), params=params, sg_order=5)
    assert result.summary["parameters"]["method"] == "paper"
    assert result.summary["parameters"]["sg_window"] == 9 and result.summary["parameters"]["sg_order"] == 5
    expected = json.loads(cli.run("process", gappy, "-o", tmp_path / "o.txt", "--params", params,
                                  "--sg-order", "5", "--json", "-").stdout)
    assert result.summary == expected


def test_threads_do_not_change_the_result(gappy):
    raw = papilio.read(gappy)
    one = papilio.process(raw, threads=1).capture.positions
    every = papilio.process(raw, threads=0).capture.positions
    np.testing.assert_array_equal(one, every)


def test_bad_options_are_usage_errors_with_the_clis_message(cli, gappy, tmp_path):
    with pytest.raises(papilio.UsageError) as raised:
        papilio.process(papilio.read(gappy), method="magic")
    done = cli.run("process", gappy, "-o", tmp_path / "o.txt", "--method", "magic", check=False)
    assert done.returncode == 2
    assert str(raised.value) in done.stderr
    with pytest.raises(papilio.UsageError, match="sg-window"):
        papilio.process(papilio.read(gappy), sg_window=4)
    with pytest.raises(papilio.UsageError, match="applies to --method papilio only") as raised:
        papilio.process(papilio.read(gappy), method="spline", hankel=False)
    done = cli.run("process", gappy, "-o", tmp_path / "o.txt", "--method", "spline", "--no-hankel", check=False)
    assert done.returncode == 2
    assert str(raised.value) in done.stderr


def test_a_window_longer_than_the_capture_is_a_data_error(flights):
    short = papilio.Capture.from_array(papilio.read(flights[0]).positions[:10].copy(), rate_hz=500,
                                       markers=["thorax", "right_wing", "left_wing"])
    with pytest.raises(papilio.DataError, match="sg-window"):
        papilio.process(short)

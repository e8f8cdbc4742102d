"""papilio.synth, bench_fill and tune against `papilio synth`, `bench-fill --json`, `tune --json`."""
import json

import numpy as np
import pytest

import papilio


def test_synth_is_the_clis_capture_and_truth(cli, tmp_path):
    out = tmp_path / "s.csv"
    cli.run("synth", "-o", out, "--seed", 7, "--asymmetry", "strong", "--markers", 5, "--duration-s", 0.3, "--exact")
    capture, truth = papilio.synth(seed=7, asymmetry="strong", markers=5, duration_s=0.3)
    written, written_truth = papilio.read(out), papilio.read(tmp_path / "s.truth.csv")
    np.testing.assert_array_equal(capture.positions, written.positions)
    np.testing.assert_array_equal(truth.positions, written_truth.positions)
    assert capture.markers == ["T", "RWD", "RWV", "LWD", "LWV"]
    assert capture.metadata["synth.seed"] == "7"
    assert np.isnan(capture.positions).any() and not np.isnan(truth.positions).any()


def test_synth_options_are_checked():
    with pytest.raises(papilio.UsageError, match="missing"):
        papilio.synth(missing_fraction=2.0)
    with pytest.raises(papilio.UsageError, match="none"):
        papilio.synth(asymmetry="lopsided")
    with pytest.raises(TypeError, match="unexpected keyword argument 'speed'"):
        papilio.synth(speed=1.0)


def test_bench_fill_is_the_clis_json(cli, flights):
    chosen = [flights[1], flights[8]]
    args = ["--seeds", "2", "--methods", "spline,paper", "--protocol", "random60"]
    expected = cli.json("bench-fill", *chosen, *args)
    got = papilio.bench_fill(chosen, seeds=2, methods=["spline", "paper"], protocol="random60")
    assert got.pop("warnings") == []
    assert got == expected


def test_bench_fill_on_captures_names_them_by_file(flights):
    captures = [papilio.read(f) for f in (flights[1], flights[8])]
    got = papilio.bench_fill(captures, seeds=1, methods=["spline"])
    by_path = papilio.bench_fill([flights[1], flights[8]], seeds=1, methods=["spline"])
    assert got == by_path
    assert [f["name"] for f in got["flights"]] == ["flight02.txt", "flight09.txt"]


def test_bench_fill_cuts_a_flight_with_gaps_and_warns(flights):
    got = papilio.bench_fill([flights[5]], seeds=1, methods=["spline"])
    assert got["warnings"] == ["flight06.txt: 11 frames with missing markers; using frames 0-167 (168 of 179)"]


def test_bench_fill_bad_protocol_is_a_usage_error(flights):
    with pytest.raises(papilio.UsageError, match="not a protocol"):
        papilio.bench_fill([flights[0]], protocol="sometimes")


def test_tune_is_the_clis_json(cli, flights, tmp_path):
    chosen = [flights[1], flights[4], flights[8]]
    params_out = tmp_path / "params.json"
    expected = cli.json("tune", *chosen, "--seeds", "1", "--params-out", params_out)
    got = papilio.tune(chosen, seeds=1)
    assert got.pop("warnings") == []
    assert got.pop("params") == json.loads(params_out.read_text())
    assert got.pop("elapsed_s") > 0 and expected.pop("elapsed_s") > 0  # wall time, the only difference
    assert got == expected


def test_tuned_params_feed_process(flights, tmp_path):
    tuned = papilio.tune([flights[1], flights[4]], seeds=1)
    params = tmp_path / "params.json"
    params.write_text(json.dumps(tuned["params"]))
    result = papilio.process(papilio.read(flights[5]), params=params)
    assert result.summary["parameters"]["sg_window"] == tuned["params"]["sg_window"]

"""papilio.clean and process(clean=...): the clean stage of `papilio clean` and `process --no-clean`."""
import json

import numpy as np
import pytest

import papilio


@pytest.fixture(scope="module")
def faulty(cli, tmp_path_factory):
    """A synthetic capture with swapped labels and spikes injected by `papilio synth --faults`."""
    path = tmp_path_factory.mktemp("faulty") / "faulty.csv"
    cli.run("synth", "-o", path, "--seed", 4, "--missing-fraction", 0.3, "--faults", "swaps=2,spikes=0.01")
    return path


def test_clean_is_the_clis_capture_and_report(cli, faulty, tmp_path):
    out, report = tmp_path / "clean.csv", tmp_path / "report.json"
    cli.run("clean", faulty, "-o", out, "--report", report, "--exact")
    raw = papilio.read(faulty)
    cleaned, got = papilio.clean(raw)
    assert got == json.loads(report.read_text())
    written = papilio.read(out)
    np.testing.assert_array_equal(cleaned.positions, written.positions)
    np.testing.assert_array_equal(cleaned.clean_kind, written.clean_kind)
    assert (cleaned.clean_kind != papilio.CleanKind.none).any()
    assert len(cleaned.clean_record) == int((cleaned.clean_kind != 0).sum())
    assert (raw.clean_kind == 0).all()  # the input is not changed


def test_clean_options_are_keywords(faulty):
    _, no_checks = papilio.clean(papilio.read(faulty), swaps=False, spikes=False, fragments=False)
    assert no_checks["changes"] == []
    with pytest.raises(papilio.UsageError):
        papilio.clean(papilio.read(faulty), spike_threshold=-1.0)
    with pytest.raises(TypeError, match="unexpected keyword argument 'spike'"):
        papilio.clean(papilio.read(faulty), spike=False)


@pytest.mark.parametrize("flags,keyword", [([], None), (["--no-clean"], False), (["--no-spikes"], {"spikes": False})])
def test_process_clean_matches_the_cli(cli, faulty, tmp_path, flags, keyword):
    expected = json.loads(cli.run("process", faulty, "-o", tmp_path / "p.csv", "--exact", *flags, "--json", "-").stdout)
    result = papilio.process(papilio.read(faulty), clean=keyword)
    assert result.summary == expected
    np.testing.assert_array_equal(result.capture.positions, papilio.read(tmp_path / "p.csv").positions)


def test_process_clean_must_be_bool_or_dict(faulty):
    with pytest.raises(TypeError, match="clean= must be bool or dict"):
        papilio.process(papilio.read(faulty), clean="yes")

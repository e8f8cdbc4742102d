"""papilio.report and papilio.export: the bytes `papilio report` and `papilio export` write."""
import pytest

import papilio


def test_report_is_the_clis_page(cli, flights, tmp_path):
    out = tmp_path / "r.html"
    cli.run("report", flights[4], "-o", out)
    html = papilio.report(papilio.read(flights[4]))
    assert html == out.read_text(encoding="utf-8")
    assert html.startswith("<!DOCTYPE html>") and "Figure 8" in html


def test_report_with_process_draws_raw_against_processed(cli, flights, tmp_path):
    out = tmp_path / "r.html"
    cli.run("report", flights[5], "--process", "-o", out)
    assert papilio.report(papilio.read(flights[5]), process=True) == out.read_text(encoding="utf-8")


def test_report_of_a_capture_without_wings_still_has_a_page():
    import numpy as np

    lone = papilio.Capture.from_array(np.zeros((20, 1, 3)), rate_hz=100, roles=["other"])
    assert "<html" in papilio.report(lone)


@pytest.mark.parametrize("suffix,fps", [(".glb", 0), (".bvh", 30)])
def test_export_writes_the_clis_file(cli, flights, tmp_path, suffix, fps):
    ours, theirs = tmp_path / f"ours{suffix}", tmp_path / f"cli{suffix}"
    args = ["--fps", fps] if fps else []
    cli.run("export", flights[4], "-o", theirs, *args)
    summary = papilio.export(papilio.read(flights[4]), ours, fps=fps)
    assert ours.read_bytes() == theirs.read_bytes()
    assert summary["bytes"] == len(ours.read_bytes())
    assert summary["rate_hz"] == (fps or 500)


def test_export_bad_extension_is_a_usage_error(flights, tmp_path):
    with pytest.raises(papilio.UsageError):
        papilio.export(papilio.read(flights[4]), tmp_path / "flight.obj")

"""papilio.analyze / table2 / figures: exactly the numbers of `papilio analyze --json`."""
import numpy as np
import pytest

import papilio


def test_analyze_one_capture_is_its_flights_entry(cli, flights):
    expected = cli.json("analyze", flights[4])
    got = papilio.analyze(papilio.read(flights[4]))
    assert got == expected["flights"][0]
    assert got["flight_number"] == 5
    assert got["velocity_m_s"] == pytest.approx(1.134, abs=5e-4)  # README's Table 2 row


def test_analyze_a_list_is_the_whole_document(cli, flights):
    expected = cli.json("analyze", *flights)
    got = papilio.analyze([papilio.read(f) for f in flights])
    assert got == expected
    assert set(got) == {"flights", "summary", "definitions"}


def test_analyze_options_are_the_clis(cli, flights):
    expected = cli.json("analyze", flights[1], "--body-axis-step", "6", "--trend-degree", "3")
    got = papilio.analyze(papilio.read(flights[1]), body_axis_step=6, trend_degree=3)
    assert got == expected["flights"][0]


def test_analyze_names_the_flight_by_file(flights):
    capture = papilio.read(flights[4])
    assert papilio.analyze(capture, file="renamed.txt")["flight_number"] is None
    assert papilio.analyze(capture, file="x/flight02.txt")["flight_number"] == 2


def test_table2_is_the_clis_printout(cli, flights):
    chosen = [flights[1], flights[4]]
    expected = cli.run("analyze", *chosen).stdout
    assert papilio.table2([papilio.read(f) for f in chosen]) == expected


def test_analyze_without_the_wing_set_is_a_data_error():
    lone = papilio.Capture.from_array(np.zeros((50, 1, 3)), rate_hz=500, roles=["other"])
    with pytest.raises(papilio.DataError):
        papilio.analyze(lone)


def test_analyze_rejects_a_mismatched_file_list(flights):
    with pytest.raises(ValueError, match="2 file names for 1 captures"):
        papilio.analyze([papilio.read(flights[0])], file=["a", "b"])


def test_figures_hold_figures_8_to_11(flights):
    capture = papilio.read(flights[4])
    figures = papilio.figures(capture)
    assert list(figures) == ["trajectories", "velocity", "undulation", "flapping", "euler", "spectrum"]
    panel = figures["trajectories"]["panels"][0]
    np.testing.assert_array_equal(panel["series"][0]["values"], capture.trajectory("thorax")[:, 0])
    assert len(panel["x"]) == capture.n_frames
    beta = figures["flapping"]["panels"][0]["series"][0]["values"]
    flight = papilio.analyze(capture)
    assert np.nanmean(beta) == pytest.approx(flight["flapping_amplitude_deg"], rel=0.1)

"""The plots' choices, as pure functions: y-limits with a minimum span around the mean, the
stick-slip index from 0 to at least 1, a one-speed sweep drawn as lines, titles naming the
scenario and horizon; and the rig figure's legends beside, not over, the curves."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from drillstring import plots, rig  # noqa: E402


def test_a_small_wobble_is_not_zoomed_into_a_swing():
    """Bit speed 60 ± 0.6 rpm: the axis spans ±5 rpm around the mean, plus 5 % of that."""
    w = 60.0 + 0.6 * np.sin(np.linspace(0, 20, 500))
    m = w.mean()
    assert plots.limits(w, "rpm") == pytest.approx((m - 5.5, m + 5.5))
    torque = 6.7 + 0.01 * np.cos(np.linspace(0, 9, 300))
    m = torque.mean()
    assert plots.limits(torque, "kN·m") == pytest.approx((m - 1.1, m + 1.1))


def test_a_wide_signal_is_shown_whole():
    """Stick-slip, 1.7-93 rpm: the data with 5 % margins (the ±5 rpm minimum is inside it), the
    bottom one at 0 (the bit does not turn back); a signed signal keeps both margins."""
    w = np.array([1.7, 40.0, 93.0, np.nan])
    pad = 0.05 * (93.0 - 1.7)
    assert plots.limits(w, "rpm") == pytest.approx((0.0, 93.0 + pad))
    v = np.array([-6.0, 12.0])
    assert plots.limits(v, "mm/s") == pytest.approx((-6.0 - 0.9, 12.0 + 0.9))
    assert plots.limits([np.nan, np.nan], "rpm") is None


def test_a_quantity_that_is_never_negative_is_not_drawn_below_zero():
    """A contact force of 0.48-0.50 kN: from 0 to the mean + 5 kN (+5 % of the span)."""
    f = np.array([0.484, 0.492, 0.499])
    top = f.mean() + 5.0 + 0.05 * 10.0
    assert plots.limits(f, "kN") == pytest.approx((0.0, top))
    assert plots.limits(-f, "kN")[0] < -5.0  # a signed one keeps its span


def test_the_ssi_axis_reaches_the_stick_slip_boundary():
    assert plots.ssi_limits([0.02, 0.03, np.nan]) == pytest.approx((0.0, 1.05))
    assert plots.ssi_limits([0.5, 1.93]) == pytest.approx((0.0, 1.93 * 1.05))
    assert plots.ssi_limits([np.nan]) == pytest.approx((0.0, 1.05))


MAP_AXES = ("wob_setpoint", "top_drive_speed")


@pytest.mark.parametrize(
    "axes, kind",
    [
        ([("wob_setpoint", [60e3, 100e3, 140e3]), ("top_drive_speed", [6.28])], "line"),
        ([("top_drive_speed", [3.14, 6.28]), ("wob_setpoint", [1e5, 1e5])], "line"),
        ([("wob_setpoint", [8e4, 1.2e5]), ("top_drive_speed", [6.0, 9.0])], "map"),
        ([("wob_setpoint", [8e4, 1.2e5]), ("friction_coefficient", [0.2, 0.3])], None),
    ],
)
def test_a_sweep_of_one_speed_is_drawn_as_lines(axes, kind):
    assert plots.map_kind(axes, MAP_AXES) == kind


def test_titles_name_the_scenario_and_the_horizon():
    assert plots.title("Sweep", {"config_file": "/x/case2.json"}, 60.0) == "Sweep: case2.json, 60 s"
    assert "embedded scenario" in plots.title("Run", {}, 5.0)


def test_the_rig_figures_legends_cover_no_axes(tmp_path):
    """rig.png from three made-up runs: every legend's box lies outside every panel's."""
    t = np.arange(1, 501) * 0.01
    runs = {
        c: {
            "time": t,
            "bit_angular_velocity": 3.14 + k * np.sin(t),
            "surface_torque": 6700.0 + 100 * k * np.cos(t),
            "stick_slip_index": np.where(t < 2.01, np.nan, 0.1 * k),
        }
        for k, c in enumerate(rig.CONTROLLERS)
    }
    import matplotlib.pyplot as plt

    figures = []
    real_close = plt.close
    plt.close = figures.append  # keep the figure to measure it
    try:
        rig.plot(runs, 2.0, "test", tmp_path / "rig.png", None)
    finally:
        plt.close = real_close
    (fig,) = figures
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    legends = [a.get_legend() for a in fig.axes if a.get_legend() is not None]
    assert len(legends) == 2
    for legend in legends:
        box = legend.get_window_extent(renderer)
        for a in fig.axes:
            assert not box.overlaps(a.get_window_extent(renderer)), a.get_ylabel()
    real_close(fig)
    assert (tmp_path / "rig.png").stat().st_size > 10_000

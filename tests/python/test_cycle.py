"""The stand cycle's and the broomstick chart's own pieces (`drillstring cycle`,
docs/drilling.md): the soft-string model against closed forms, and the J-well moved to another
bit depth."""

import json

import numpy as np
import pytest

from conftest import ROOT
from drillstring import cycle

J_WELL = json.loads((ROOT / "resources" / "j_well.json").read_text())


def straight(inc_deg):
    """The J-well's string in a straight hole at `inc_deg`, in mud-free steel."""
    return {
        **J_WELL,
        "survey": [
            {"md": 0.0, "inc_deg": inc_deg, "azi_deg": 0.0},
            {"md": 1000.0, "inc_deg": inc_deg, "azi_deg": 0.0},
        ],
    }


def weight(sc):
    """The string's weight (N), Σ ρ A g L."""
    return sum(
        7850.0 * np.pi / 4 * (s["od"] ** 2 - s["id"] ** 2) * cycle.GRAVITY * s["length"]
        for s in sc["string"]
    )


@pytest.mark.parametrize("inc", [0.0, 30.0, 60.0])
def test_the_soft_string_in_a_straight_hole_is_its_closed_form(inc):
    """No curvature: T = W (cos θ ± μ sin θ), to 1e-4 (the 1 cm cells at section ends)."""
    sc, mu, th = straight(inc), 0.3, np.radians(inc)
    w = weight(sc)
    for direction in (1.0, -1.0, 0.0):
        expected = w * (np.cos(th) + direction * mu * np.sin(th))
        assert cycle.soft_string(sc, mu, direction) == pytest.approx(expected, rel=1e-4)


def test_the_build_makes_pick_up_heavier_than_its_straight_parts():
    """In the J-well pick-up > rotating > slack-off, and μ = 0 gives the rotating load."""
    up, turn, down = (cycle.soft_string(J_WELL, 0.2, d) for d in (1.0, 0.0, -1.0))
    assert up > turn > down
    assert cycle.soft_string(J_WELL, 0.0, 1.0) == pytest.approx(turn, rel=1e-12)


def test_the_well_at_another_depth_ends_its_string_and_hole_at_the_bit():
    sc = cycle.at_depth(J_WELL, 450.0)
    assert sum(s["length"] for s in sc["string"]) == pytest.approx(450.0)
    assert sc["bit_depth"] == 450.0
    assert max(h["bottom"] for h in sc["hole"]) == 450.0
    assert [h["name"] for h in sc["hole"]] == ["casing"]
    assert J_WELL["bit_depth"] == 752.3, "the template is left as it was"


@pytest.mark.parametrize("inc", [0.0, 30.0, 60.0])
def test_the_soft_string_torque_in_a_straight_hole_is_its_closed_form(inc):
    """No curvature: each section lies on the low side with N = w sin θ, so the torque is
    Σ μ w sin θ r_p L, to 1e-4."""
    sc, mu, th = straight(inc), 0.3, np.radians(inc)
    expected = sum(
        mu * np.sin(th) * s["od"] / 2 * s["length"]
        * 7850.0 * np.pi / 4 * (s["od"] ** 2 - s["id"] ** 2) * cycle.GRAVITY
        for s in sc["string"]
    )  # fmt: skip
    got = cycle.soft_string_torque(sc, mu)
    assert got == pytest.approx(expected, rel=1e-4, abs=1e-9)

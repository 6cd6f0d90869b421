"""The paper's cases and sensor depths (Li et al. 2026), and where the scenarios live."""

import json
import pathlib

# The repository's resources/ (the package is installed from python/ in it).
RESOURCES = pathlib.Path(__file__).resolve().parents[2] / "resources"

# name: (scenario file in resources/, what the hole is)
CASES = {
    "I": ("default_scenario.json", "circular open hole"),
    "II": ("case2.json", "elliptical bottom 150 m, major axis at 0°"),
    "III": ("case3.json", "elliptical bottom 150 m, major axis at 90°"),
}
DEPTHS = [2726.0, 4627.0, 6017.0, 6175.0]  # m: the paper's sensors (Figs 9-12)
PAPER_BIT_AXIAL_MM_S = {"I": 4.0, "II": 12.0, "III": 14.0}  # its bit axial-velocity peaks
SHORT = (
    pathlib.Path(__file__).resolve().parents[2] / "tests" / "python" / "data" / "short_string.json"
)


def scenario_path(case):
    return RESOURCES / CASES[case][0]


def scenario(case):
    """A case's scenario as a dict."""
    return json.loads(scenario_path(case).read_text())


def sensor_starts():
    """The start values that put the FMU's four sensors at the paper's depths."""
    return {f"sensor_depth_{k}": d for k, d in enumerate(DEPTHS, 1)}


def sensor_signals(r):
    """(label, {component: series}) per location: the four sensors and the bit."""
    out = []
    for k, d in enumerate(DEPTHS, 1):
        out.append(
            (
                f"{d:.0f} m",
                {
                    "axial": r[f"sensor{k}_axial_velocity"],
                    "lateral N1": r[f"sensor{k}_lateral_velocity_n1"],
                    "lateral N2": r[f"sensor{k}_lateral_velocity_n2"],
                    "angular": r[f"sensor{k}_angular_velocity"],
                },
            )
        )
    out.append(("bit", {"axial": r["bit_axial_velocity"], "angular": r["bit_angular_velocity"]}))
    return out

"""The rig from its shipped files in three engines: fmpy.ssp and Ecos from rig/rig.ssp, libcosim
from rig/OspSystemStructure.xml (its ports connected by VariableGroupConnection) and from
rig/rig.ssp. No runner is given a value: each engine runs what the files bind (stiff_pi, 30 rpm,
the drive started at the string's steady torque), 20 s, and the bit speed's mean must agree with
the project's own master loop (rig.run_reference, given the operating point and no file).
`pytest -s` prints the means."""

import numpy as np
import pytest

from drillstring import rig
from drillstring.signal import rad_s

STOP, STEP = 20.0, 0.01
SPEED = rad_s(30)

ENGINES = {
    "fmpy.ssp": lambda: rig.run_fmpy(STOP, STEP),
    "Ecos": lambda: rig.run_ecos(STOP, STEP),
    "libcosim, OspSystemStructure.xml": lambda: rig.run_libcosim(STOP, STEP),
    "libcosim, rig.ssp": lambda: rig.run_libcosim(STOP, STEP, config=rig.SSP),
}


@pytest.fixture(scope="module")
def intended(fmu_path, topdrive_path):
    assert rig.SSP.exists() and rig.OSP.exists(), "build them first: cargo run --release -p fmu"
    return rig.point("stiff_pi", SPEED, rig.steady_surface_torque(SPEED))


@pytest.fixture(scope="module")
def reference(intended):
    return rig.run_reference(intended, STOP, STEP)


def test_the_files_bind_the_intended_operating_point(intended):
    """rig.ssp's Components bind what run_reference is given; the drive's start torque is the
    string's steady torque at 30 rpm to the N·m the file gives."""
    name, bound = rig.operating_point()
    assert name == "30rpm"
    assert bound.keys() == intended.keys()
    for k, v in intended.items():
        tolerance = 0.5 if k == "TopDrive.surface_torque" else 1e-12
        assert bound[k] == (v if isinstance(v, str) else pytest.approx(v, abs=tolerance)), k


@pytest.mark.parametrize("engine", ENGINES)
def test_the_engine_runs_the_operating_point(reference, engine):
    r = ENGINES[engine]()
    assert len(r["time"]) == len(reference["time"]) == round(STOP / STEP)
    mean, ref = r["bit_angular_velocity"].mean(), reference["bit_angular_velocity"].mean()
    print(
        f"\n{engine}: bit speed mean {mean:.6f} rad/s, the reference loop's {ref:.6f} "
        f"({mean / ref - 1:+.1e})"
    )
    # The drive held 30 rpm, not the FMUs' default 60 (what an unapplied binding leaves).
    assert r["top_drive_speed"].mean() == pytest.approx(SPEED, rel=0.02)
    # Within 0.5 % of the reference, so that any two engines agree within 1 %.
    assert mean == pytest.approx(ref, rel=0.005)


def test_libcosim_takes_a_step_other_than_the_files(intended):
    """OspSystemStructure.xml fixes libcosim's step at 0.01 s: at 5 ms the rig runs from rig.ssp,
    its execution ends at the last row's time, and its bit speed follows the reference loop's at
    5 ms (the 0.01 s run's rows, labelled 5 ms, would be twice as far on)."""
    stop, step = 0.5, 0.005
    assert rig.osp_base_step(rig.OSP) == 0.01
    r = rig.run_libcosim(stop, step)
    ref = rig.run_reference(intended, stop, step)
    coarse = rig.run_reference(intended, 2 * stop, 2 * step)
    assert len(r["time"]) == len(ref["time"]) == round(stop / step)
    ours = np.max(np.abs(r["bit_angular_velocity"] - ref["bit_angular_velocity"]))
    mislabelled = np.max(np.abs(coarse["bit_angular_velocity"] - ref["bit_angular_velocity"]))
    print(
        f"\nlargest bit speed difference: {ours:.2e} rad/s; a 0.01 s run so labelled: {mislabelled:.2e}"
    )
    assert ours < 0.01 * mislabelled

"""drillstring sweep and the study engine: a Dask sweep equals serial fmpy runs bit for bit,
failed points are recorded without stopping the sweep, a reset instance equals a fresh one, the
CSV and the map agree, a repeated sweep comes from the cache, an interrupted one keeps what
finished."""

import csv
import socket
import subprocess
import sys

import fmpy
import numpy as np
import pytest
from distributed import Client

from conftest import SHORT
from drillstring import study, sweep
from drillstring.fmu import Instance

H = 1.5  # s: the short string at these points runs ~0.2-0.6 wall s per simulated s
AXES = [("wob_setpoint", [80e3, 120e3]), ("top_drive_speed", [6.0, 9.0])]
# A stick-slip window that is full within the horizons here (1 s and H; with the FMU's 20 s
# every SSI would be NaN).
START = {"config_file": str(SHORT), "ssi_window": 0.5}


def reference(fmu_path, values, horizon):
    """The result columns from fmpy.simulate_fmu (a fresh instance, fmpy's own loop and
    recorder at 0.01 s): the SSI at the horizon, means, minimum and maximum over t > horizon/2."""
    r = fmpy.simulate_fmu(
        fmu_path,
        stop_time=horizon,
        output_interval=0.01,
        start_values=values,
        output=sweep.RECORDED,
    )
    assert r["time"][-1] == pytest.approx(horizon)
    last = r[r["time"] > horizon / 2 + 1e-9]
    assert len(last) == round(horizon / 0.02)
    return {
        "stick_slip_index": r["stick_slip_index"][-1],
        "mean_rop": np.mean(last["rop"]),
        "mean_surface_torque": np.mean(last["surface_torque"]),
        "mean_weight_on_bit": np.mean(last["weight_on_bit"]),
        "min_weight_on_bit": np.min(last["weight_on_bit"]),
        "max_contact_force": np.max(last["max_contact_force"]),
    }


def read_csv(path):
    """The rows of a sweep CSV as text, the units row (the first after the header) left out."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))[1:]


@pytest.fixture(scope="module")
def result(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    rows, maps = sweep.sweep(fmu_path, AXES, START, H, out, workers=2, progress=False, fmt="csv")
    return out, rows, maps


def test_two_by_two_on_two_workers_equals_serial_fmpy_runs(result, fmu_path):
    out, rows, _ = result
    assert [(r["wob_setpoint"], r["top_drive_speed"]) for r in rows] == [
        (80e3, 6.0),
        (80e3, 9.0),
        (120e3, 6.0),
        (120e3, 9.0),
    ]
    csv_rows = read_csv(out / "sweep.csv")
    ssi = set()
    for row, c in zip(rows, csv_rows):
        assert row["error"] == "" and c["error"] == ""
        point = {
            **START,
            "wob_setpoint": row["wob_setpoint"],
            "top_drive_speed": row["top_drive_speed"],
        }
        ref = reference(fmu_path, point, H)
        for k in sweep.RESULTS:
            assert row[k] == ref[k], (point, k, row[k], ref[k])  # bit for bit
            assert float(c[k]) == ref[k]  # the CSV round-trips the doubles
        assert abs(row["mean_weight_on_bit"] - row["wob_setpoint"]) < 0.01 * row["wob_setpoint"]
        ssi.add(row["stick_slip_index"])
    assert len(ssi) == 4  # four different runs, not one repeated


def test_csv_columns_and_the_map_show_the_csv(result):
    out, rows, maps = result
    with open(out / "sweep.csv", newline="") as f:
        header = next(csv.reader(f))
    assert header == [
        "wob_setpoint",
        "top_drive_speed",
        "stick_slip_index",
        "mean_rop",
        "mean_surface_torque",
        "mean_weight_on_bit",
        "min_weight_on_bit",
        "max_contact_force",
        "error",
    ]
    png = (out / "ssi_map.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    [(title, rpm, kn, z)] = maps
    np.testing.assert_allclose(rpm, [6.0 * 30 / np.pi, 9.0 * 30 / np.pi], rtol=1e-15)
    np.testing.assert_array_equal(kn, [80.0, 120.0])
    for c in read_csv(out / "sweep.csv"):
        i = [80e3, 120e3].index(float(c["wob_setpoint"]))
        j = [6.0, 9.0].index(float(c["top_drive_speed"]))
        assert z[i, j] == float(c["stick_slip_index"])
    # The points as they finished: the same rows, in the order the workers returned them.
    done = read_csv(out / "points_done.csv")
    key = lambda r: (r["wob_setpoint"], r["top_drive_speed"])  # noqa: E731
    assert sorted(done, key=key) == sorted(read_csv(out / "sweep.csv"), key=key)


def test_a_repeated_sweep_comes_from_the_cache(result, fmu_path):
    """The same sweep into the same directory again: every point from DIR/runs, no cluster
    (the scheduler's address is one nothing listens on), the same rows."""
    out, rows, _ = result
    again, _ = sweep.sweep(
        fmu_path,
        AXES,
        START,
        H,
        out,
        scheduler="tcp://127.0.0.1:9",
        progress=False,
    )
    assert again == rows


# A Dask worker on a machine without this repository: the package's editable finder removed.
WORKER = """
import sys
sys.meta_path = [f for f in sys.meta_path
                 if not getattr(f, "__module__", "").startswith("__editable__")]
try:
    import drillstring
    raise SystemExit("drillstring is importable")
except ImportError:
    pass
from distributed.cli.dask_worker import main
sys.argv = ["dask-worker", sys.argv[1], "--nthreads", "1", "--no-nanny"]
main()
"""


@pytest.fixture
def scheduler(tmp_path):
    """A Dask scheduler and one worker that cannot import the package: its address."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    address = f"tcp://127.0.0.1:{port}"
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    procs = [
        subprocess.Popen(
            [*dask, "--host", "127.0.0.1", "--port", str(port), "--dashboard-address", ":0"],
            stderr=subprocess.DEVNULL,
        )
    ]
    (tmp_path / "worker.py").write_text(WORKER)
    procs.append(
        subprocess.Popen(
            [sys.executable, str(tmp_path / "worker.py"), address],
            cwd=tmp_path,
            stderr=subprocess.DEVNULL,
        )
    )
    yield address
    for p in procs:
        p.terminate()
        p.wait(timeout=30)


def test_a_cluster_without_the_package_runs_the_sweep(result, fmu_path, scheduler, tmp_path):
    """Through --scheduler, on a worker that has the requirements but not this repository (the
    package goes to it as a zip, the FMU and the scenario inside a plugin): the same rows as the
    LocalCluster's, bit for bit."""
    _, rows, _ = result
    with Client(scheduler) as client:
        client.wait_for_workers(1, timeout=60)  # none if the package were importable there
    again, _ = sweep.sweep(
        fmu_path,
        AXES,
        START,
        H,
        tmp_path / "out",
        scheduler=scheduler,
        progress=False,
    )
    assert again == rows


def test_failed_point_is_recorded_and_the_others_complete(fmu_path, tmp_path):
    """A negative friction coefficient (which the command line refuses before it starts) given
    to the engine: the FMU refuses it (fmi2Error), its row says why, the points before and
    after it match fmpy."""
    axes = [("friction_coefficient", [0.15, -0.1, 0.25])]
    start = {**START, "bit_law": "formation", "autodriller": True}
    rows, _ = sweep.sweep(
        fmu_path, axes, start, 1.0, tmp_path, workers=1, progress=False, fmt="csv"
    )
    assert [r["error"] != "" for r in rows] == [False, True, False]
    rows = read_csv(tmp_path / "sweep.csv")
    assert [r["friction_coefficient"] for r in rows] == ["0.15", "-0.1", "0.25"]
    assert "friction_coefficient = -0.1 is outside" in rows[1]["error"]
    assert rows[1]["stick_slip_index"] == "nan"
    for r in (rows[0], rows[2]):
        assert r["error"] == ""
        ref = reference(
            fmu_path,
            {
                **START,
                "bit_law": "formation",
                "friction_coefficient": float(r["friction_coefficient"]),
            },
            1.0,
        )
        for k in sweep.RESULTS:
            assert float(r[k]) == ref[k], k
    assert rows[0]["mean_surface_torque"] != rows[2]["mean_surface_torque"]
    assert (tmp_path / "sweep_friction_coefficient.png").stat().st_size > 10_000


def test_an_interrupted_study_keeps_what_finished(fmu_path, tmp_path):
    """Ctrl-C (KeyboardInterrupt) after the first of two runs: the first is on disk, and the
    next run_all computes only the second."""
    runs = [
        study.Run(
            f"r{k}", {"config_file": str(SHORT), "wob_setpoint": w}, 0.5, 0.01, ("weight_on_bit",)
        )
        for k, w in enumerate([80e3, 120e3])
    ]

    def interrupt(run, result):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        study.run_all(fmu_path, runs, tmp_path, workers=1, progress=False, done=interrupt)
    kept = [r.key for r in runs if study.load(tmp_path, r.key) is not None]
    assert len(kept) == 1
    computed = []
    results = study.run_all(
        fmu_path,
        runs,
        tmp_path,
        workers=1,
        progress=False,
        done=lambda run, result: computed.append((run.key, "cpu" in result)),
    )
    assert sorted(results) == ["r0", "r1"] and all(not r["error"] for r in results.values())
    # The kept run came from the cache first (its meta has a signature), then the other one.
    assert computed[0][0] == kept[0] and "signature" in results[kept[0]]
    assert "signature" not in results[computed[1][0]]


def run_one(inst, values, horizon):
    run = study.Run("one", values, horizon, sweep.DT, tuple(sweep.RECORDED))
    result = study.simulate(inst, run)
    return sweep.row_of(result, horizon, 20.0), result  # the FMU's ssi_window: the SSI is NaN


def test_bad_string_value_gives_an_error_row(md, unzipped):
    inst = Instance(md, unzipped)
    row, _ = run_one(inst, {"config_file": str(SHORT), "bit_law": "granite"}, 0.5)
    inst.close()
    assert "bit_law 'granite' is not one of" in row["error"]
    assert all(np.isnan(row[k]) for k in sweep.RESULTS)


def test_reset_reuse_equals_a_fresh_instance(md, unzipped):
    """A run with other parameters and inputs, fmi2Reset, then point B: the whole recorded
    history of B equals B on a fresh instance bit for bit (reset forgets the overrides)."""
    a = {
        "config_file": str(SHORT),
        "friction_coefficient": 0.35,
        "wob_setpoint": 80e3,
        "top_drive_speed": 9.0,
    }
    b = {"config_file": str(SHORT), "wob_setpoint": 120e3}
    reused = Instance(md, unzipped, name="reused")
    ra, first = run_one(reused, a, 1.0)
    rb, history = run_one(reused, b, 1.0)
    fresh = Instance(md, unzipped, name="fresh")
    rf, fresh_history = run_one(fresh, b, 1.0)
    assert ra["error"] == rb["error"] == rf["error"] == ""
    assert history["time"].shape == (101,)
    for k in sweep.RECORDED:
        np.testing.assert_array_equal(history[k], fresh_history[k])
    assert rb == rf
    assert not np.array_equal(first["stick_slip_index"], fresh_history["stick_slip_index"])
    reused.close()
    fresh.close()

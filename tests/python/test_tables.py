"""The tables the commands write: Parquet and CSV read back with the same values, units and
notes; the stick-slip index NaN until its window (and one of its 200 bins) is full; a sweep
writes Parquet by default, its one-speed map drawn as lines."""

import math

import fmpy
import numpy as np
import pyarrow.parquet as pq
import pytest

from conftest import SHORT
from drillstring import cli, sweep, tables

COLUMNS = {
    "time": np.arange(5) * 0.01,
    "stick_slip_index": np.array([np.nan, np.nan, 0.25, 1.0 / 3.0, 2.0]),
    "surface_torque": np.array([6733.327631, 1e-300, -0.0, 5e12, math.pi]),
}
UNITS = {"time": "s", "stick_slip_index": "1", "surface_torque": "N.m"}
NOTES = {"stick_slip_index": tables.ssi_note(20.0)}


@pytest.mark.parametrize("fmt", tables.FORMATS)
def test_a_table_reads_back_with_its_units(fmt, tmp_path):
    path = tables.write(tmp_path / "t", COLUMNS, UNITS, NOTES, fmt)
    assert path.suffix == f".{fmt}"
    columns, units, notes = tables.read(path)
    assert list(columns) == list(COLUMNS) and units == UNITS and notes == NOTES
    for name, values in COLUMNS.items():
        np.testing.assert_array_equal(columns[name], values, err_msg=name)  # NaN where NaN


def test_parquet_holds_the_units_in_each_fields_metadata(tmp_path):
    """Read by pyarrow itself, not by tables.read."""
    tables.write(tmp_path / "t", COLUMNS, UNITS, NOTES, "parquet")
    schema = pq.read_schema(tmp_path / "t.parquet")
    assert schema.field("surface_torque").metadata == {b"unit": b"N.m"}
    meta = schema.field("stick_slip_index").metadata
    assert meta[b"unit"] == b"1" and meta[b"note"].startswith(b"NaN until t >= 20.1 s")


def test_the_csv_has_a_units_row_under_the_names(tmp_path):
    tables.write(tmp_path / "t", COLUMNS, UNITS, NOTES, "csv")
    names, units = (tmp_path / "t.csv").read_text().splitlines()[:2]
    assert names == "time,stick_slip_index,surface_torque"
    assert units == f"s,1; {NOTES['stick_slip_index']},N.m"


def test_the_ssi_is_nan_until_its_window_and_a_bin_are_full():
    """A 20 s window in 200 bins: the FMU's first bin (the steady start's) is replaced when the
    ring wraps at 20 s; from 20.1 s on only the run is in the window."""
    t = np.round(np.arange(3001) * 0.01, 10)
    ssi = np.linspace(0.1, 0.9, t.size)
    out = tables.honest({"time": t, "stick_slip_index": ssi, "rop": ssi}, 20.0)
    first = int(np.argmax(np.isfinite(out["stick_slip_index"])))
    assert t[first] == 20.1 and np.all(np.isnan(out["stick_slip_index"][:first]))
    np.testing.assert_array_equal(out["stick_slip_index"][first:], ssi[first:])
    np.testing.assert_array_equal(out["rop"], ssi)  # the others as they are
    assert math.isnan(tables.ssi_at(0.5, 20.0, 20.0)) and tables.ssi_at(0.5, 20.1, 20.0) == 0.5


def test_a_sweep_writes_parquet_and_one_speed_as_lines(fmu_path, tmp_path):
    """Two WOBs at one speed, 0.3 s (shorter than the 20 s window): sweep.parquet by default
    with the units and the SSI NaN; ssi_map.png drawn (as lines: no map is returned)."""
    axes = [("wob_setpoint", [80e3, 120e3]), ("top_drive_speed", [6.0])]
    start = {"config_file": str(SHORT)}
    rows, maps = sweep.sweep(fmu_path, axes, start, 0.3, tmp_path, workers=1, progress=False)
    assert maps == [] and (tmp_path / "ssi_map.png").stat().st_size > 10_000
    columns, units, notes = tables.read(tmp_path / "sweep.parquet")
    assert units["wob_setpoint"] == "N" and units["mean_rop"] == "m/s"
    assert units["mean_surface_torque"] == "N.m" and "NaN until t >= 20.1 s" in notes[tables.SSI]
    assert np.all(np.isnan(columns[tables.SSI]))
    np.testing.assert_array_equal(columns["mean_rop"], [r["mean_rop"] for r in rows])
    assert list(columns["error"]) == ["", ""]
    assert not (tmp_path / "sweep.csv").exists()


def test_run_writes_parquet_with_fmpys_values_and_the_fmus_units(fmu_path, tmp_path, md):
    """`drillstring run --format parquet`: fmpy.simulate_fmu's outputs at the same points, bit
    for bit, each field with the unit modelDescription.xml declares."""
    argv = ["run", "--fmu", fmu_path, "--horizon", "0.1", "--scenario", str(SHORT)]
    assert cli.main([*argv, "--format", "parquet", "--out", str(tmp_path)]) == 0
    columns, units, notes = tables.read(tmp_path / "default.parquet")
    ref = fmpy.simulate_fmu(
        fmu_path, stop_time=0.1, output_interval=0.01, start_values={"config_file": str(SHORT)}
    )
    declared = {v.name: v.unit for v in md.modelVariables if v.causality == "output"}
    for name in ("time", "bit_angular_velocity", "weight_on_bit", "surface_torque", "hook_load"):
        np.testing.assert_array_equal(columns[name], ref[name], err_msg=name)
        assert units[name] == declared.get(name, "s"), name
    assert np.all(np.isnan(columns[tables.SSI])) and tables.SSI in notes

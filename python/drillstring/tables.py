"""The tables the commands write, as Parquet or CSV, each column with its unit, and the
stick-slip index made honest: NaN until its window is full.

CSV: the first line names the columns, the second gives each column's unit, then the rows. A
unit cell may carry a note after "; " (e.g. `1; NaN until t >= 20.1 s: ...`); read() splits it
off. The doubles are written to round-trip (Python's repr). Parquet: the same columns, each
field's metadata holding `unit` and, where there is one, `note`.

The stick-slip index is the FMU's (ω_max − ω_min)/(2 ω_mean) of the bit speed over its last
`ssi_window` s, kept in 200 bins (src/indicators.rs, docs/drilling.md). The FMU starts the
window full of the steady start's speed and replaces the first bin only when the ring of bins
wraps, after one window: before t = ssi_window·(1 + 1/200) the index mixes that assumed history
with the run's, and reads as a stick-slip growing while the window fills. So every table and
plot here gives NaN there. The FMU's other history-based outputs (rop, depth_of_cut, mse: over
the bit's last revolution) start from the steady start's cut history, which is the run's own
(docs/drilling.md), and are kept as they are.
"""

import csv
import math
import pathlib

import numpy as np

SSI = "stick_slip_index"
SSI_BINS = 200  # the FMU's bins of the window (src/indicators.rs, BINS)
FORMATS = ("parquet", "csv")


def ssi_full_at(window):
    """The first time (s) the FMU's stick-slip index holds only the run's own history."""
    return window * (1.0 + 1.0 / SSI_BINS)


def ssi_note(window):
    return (
        f"NaN until t >= {ssi_full_at(window):g} s: the {window:g} s window "
        "(ssi_window) is not full of the run before"
    )


def honest(columns, window):
    """The columns ({name: array}, with "time") with the stick-slip index NaN where its window
    is not full yet (a copy; the other columns as they are)."""
    if SSI not in columns:
        return dict(columns)
    ssi = np.array(columns[SSI], dtype=float)
    ssi[np.asarray(columns["time"]) < ssi_full_at(window) - 1e-9] = np.nan
    return {**columns, SSI: ssi}


def ssi_at(value, horizon, window):
    """The index read at the end of a run of `horizon` s: NaN if its window is not full."""
    return value if horizon >= ssi_full_at(window) - 1e-9 else math.nan


def output_units(model, names):
    """{name: unit} of FMU outputs as modelDescription.xml declares them ('1' without one),
    time in s."""
    units = {}
    for n in names:
        var = model.variables.get(n)
        if n == "time":
            units[n] = "s"
        else:
            units[n] = (var.unit or "1") if var is not None and var.type == "Real" else "1"
    return units


def window_of(model, start):
    """A run's ssi_window (s): its start value, else the FMU's."""
    return float(start.get("ssi_window", model.variables["ssi_window"].start))


def save_run(model, stem, columns, window, fmt):
    """A run's outputs ({name: array}, with "time") as a table with their units, the SSI NaN
    until its window is full. Returns the path written."""
    return write(
        stem,
        honest(columns, window),
        output_units(model, columns),
        {SSI: ssi_note(window)} if SSI in columns else {},
        fmt,
    )


def path_of(stem, fmt):
    return pathlib.Path(f"{stem}.{fmt}")


def write(stem, columns, units, notes=None, fmt="csv"):
    """{name: array or list} as STEM.parquet or STEM.csv with each column's unit (and note).
    Returns the path written."""
    notes = notes or {}
    path = path_of(stem, fmt)
    if fmt == "parquet":
        write_parquet(path, columns, units, notes)
    else:
        write_csv(path, columns, units, notes)
    return path


def unit_cell(name, units, notes):
    unit = units.get(name, "")
    return f"{unit}; {notes[name]}" if name in notes else unit


def cell(x):
    """A value as CSV text: a double by repr (round-trips), a boolean as true/false."""
    if isinstance(x, (bool, np.bool_)):
        return "true" if x else "false"
    if isinstance(x, (float, np.floating)):
        return repr(float(x))
    return str(x)


def write_csv(path, columns, units, notes):
    names = list(columns)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        w.writerow([unit_cell(n, units, notes) for n in names])
        for row in zip(*(columns[n] for n in names)):
            w.writerow([cell(x) for x in row])


def write_parquet(path, columns, units, notes):
    import pyarrow as pa
    import pyarrow.parquet as pq

    fields, arrays = [], []
    for name, values in columns.items():
        array = pa.array(np.asarray(values) if isinstance(values, np.ndarray) else list(values))
        meta = {"unit": units.get(name, "")}
        if name in notes:
            meta["note"] = notes[name]
        fields.append(pa.field(name, array.type, metadata=meta))
        arrays.append(array)
    pq.write_table(pa.Table.from_arrays(arrays, schema=pa.schema(fields)), path)


def read(path):
    """A table written by write(): ({name: numpy array (floats where every cell is a number,
    else text)}, {name: unit}, {name: note})."""
    path = pathlib.Path(path)
    if path.suffix == ".parquet":
        return read_parquet(path)
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, unit_row, body = rows[0], rows[1], rows[2:]
    units, notes = {}, {}
    for name, text in zip(names, unit_row):
        unit, _, note = text.partition("; ")
        units[name] = unit
        if note:
            notes[name] = note
    columns = {n: column([r[i] for r in body]) for i, n in enumerate(names)}
    return columns, units, notes


def column(texts):
    try:
        return np.array([float(t) for t in texts])
    except ValueError:
        return np.array(texts, dtype=object)


def read_parquet(path):
    import pyarrow.parquet as pq

    table = pq.read_table(path)
    columns, units, notes = {}, {}, {}
    for field in table.schema:
        meta = {k.decode(): v.decode() for k, v in (field.metadata or {}).items()}
        units[field.name] = meta.get("unit", "")
        if "note" in meta:
            notes[field.name] = meta["note"]
        columns[field.name] = table.column(field.name).to_numpy(zero_copy_only=False)
    return columns, units, notes

"""What the plots share, chosen so that a drilling engineer reads them at a glance: the
scenario and horizon in the title, y-limits that show the operating value and never zoom a
small wobble into a violent-looking swing, the stick-slip index on 0 to at least 1 (1 is the
stick-slip boundary), legends beside the axes, not over the curves.

Minimum spans (half the y-range around the signal's mean, in the plots' units): bit and top
speed ±5 rpm, torques ±1 kN·m, WOB ±5 kN, ROP ±2 m/h, bit axial velocity ±1 mm/s. A signal
wider than its minimum is shown whole, with 5 % margins; one that is never negative is not
drawn below 0.
"""

import math
import os

import numpy as np

# The smallest half-span of each kind of y-axis, in the unit it is drawn in.
MIN_HALF_SPAN = {
    "rpm": 5.0,
    "kN·m": 1.0,
    "kN": 5.0,
    "m/h": 2.0,
    "mm/s": 1.0,
}
SSI_TOP = 1.0  # the SSI axis reaches at least the stick-slip boundary
MARGIN = 0.05


def limits(values, unit):
    """(bottom, top) of a y-axis for `values` drawn in `unit`: the data and at least
    MIN_HALF_SPAN[unit] either side of their mean, with margins, and not below 0 for data that
    are not (a force, a speed that never reverses); None when nothing is finite (matplotlib's
    default)."""
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return None
    half = MIN_HALF_SPAN.get(unit, 0.0)
    mean = float(x.mean())
    lo, hi = min(float(x.min()), mean - half), max(float(x.max()), mean + half)
    pad = MARGIN * (hi - lo) if hi > lo else max(abs(mean), 1.0) * MARGIN
    bottom = lo - pad
    if x.min() >= 0.0:
        bottom = max(bottom, 0.0)
    return bottom, hi + pad


def ssi_limits(values):
    """(0, top) of a stick-slip index axis: up to the stick-slip boundary at least."""
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x)]
    top = max(SSI_TOP, float(x.max()) if x.size else 0.0)
    return 0.0, top * (1.0 + MARGIN)


def map_kind(axes, map_axes):
    """How a sweep's SSI is drawn against the two `map_axes` (names): "map" when each has two
    values or more, "line" when one of them has a single value (a map of one row is empty),
    None when the sweep lacks either."""
    values = dict(axes)
    if not all(a in values for a in map_axes):
        return None
    counts = [len(set(values[a])) for a in map_axes]
    return "map" if min(counts) >= 2 else "line"


def scenario_label(values):
    """The scenario a run's start values name: the config_file's name, or the embedded one."""
    config = values.get("config_file", "")
    if config:
        return os.path.basename(config)
    return "the embedded scenario (Li et al. 2026 well, Case I)"


def title(what, values, horizon):
    return f"{what}: {scenario_label(values)}, {horizon:g} s"


def legend_outside(ax, **kwargs):
    """The legend to the right of the axes, where it covers no curve."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, **kwargs)


def set_limits(ax, values, unit):
    lim = limits(values, unit)
    if lim is not None and all(math.isfinite(v) for v in lim):
        ax.set_ylim(*lim)

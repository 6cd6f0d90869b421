"""Field units on the command line: a value may carry a unit (`120rpm`, `100kN`, `25m/h`,
`1.2sg`, `9.625in`, `ft`, `klbf`); pint parses it and converts it to the SI unit the FMU takes.
A bare number is in the option's own unit (SI for --start and --axis, as the modelDescription
declares; rpm for --rpm, kN for --wob, s for durations).

A unit of the wrong dimension is refused naming what it is and what was expected; an angular
velocity must carry an angle (rpm, rad/s, deg/s): pint takes the radian as dimensionless and
would read 1 Hz as 1 rad/s.
"""

import argparse
import math

import pint

from .errors import BadInput

UREG = pint.UnitRegistry()
# Mud weights as the field gives them: specific gravity (water = 1) and pounds per gallon.
UREG.define("specific_gravity = 1000 * kilogram / meter ** 3 = sg")
UREG.define("pound_per_gallon = pound / gallon = ppg")

# What a dimension is called in a message, by an example of it.
NAMED = [
    ("a length", "9.625in"),
    ("a velocity", "25m/h"),
    ("a force", "100kN"),
    ("a torque", "10kN*m"),
    ("a time", "20s"),
    ("an angular velocity", "120rpm"),
    ("a frequency", "2Hz"),
    ("a density", "1.2sg"),
    ("a pressure", "30MPa"),
    ("a mass", "1000kg"),
    ("an angle", "90deg"),
    ("a pure number", "0.25"),
]


def dimension(unit):
    """A unit's dimension with its angle: pint's dimensionality does not see the radian."""
    return (frozenset(unit.dimensionality.items()), angle_exponent(unit))


def angle_exponent(unit):
    return UREG.get_root_units(unit)[1]._units.get("radian", 0)


DIMENSIONS = {dimension(UREG.Quantity(e).units): (n, e) for n, e in NAMED}


class Unit:
    """A unit values are converted to: shown as `text`, a number of it is `factor` times the pint
    unit `pint`."""

    def __init__(self, text, pint_unit=None, factor=1.0):
        self.text = text
        self.pint = UREG.Unit(text) if pint_unit is None else pint_unit
        self.factor = factor
        self.kind = kind(self.pint)

    @classmethod
    def of_fmi(cls, unit):
        """The unit of an FMI Unit definition (fmpy's), by its BaseUnit exponents (kg, m, s, rad)
        and factor; "1" is a pure number; None for any other without a BaseUnit (a value of it
        can only be given bare)."""
        base = unit.baseUnit
        if base is None:
            return cls(unit.name, UREG.Unit("dimensionless")) if unit.name == "1" else None
        if base.offset or any(getattr(base, k) for k in ("A", "K", "mol", "cd")):
            return None  # none of the FMU's units: not worth a conversion path
        pint_unit = UREG.Unit("dimensionless")
        for symbol in ("kg", "m", "s", "rad"):
            pint_unit *= UREG.Unit(symbol) ** getattr(base, symbol)
        return cls(unit.name, pint_unit, base.factor)

    def number(self, quantity):
        """A pint quantity as a number of this unit."""
        return float(quantity.to(self.pint).magnitude) / self.factor


def kind(unit):
    """(name, example) of a unit's dimension, e.g. ("a force", "100kN")."""
    return DIMENSIONS.get(dimension(unit), (f"of dimension {unit.dimensionality}", None))


def quantity(text, unit, option):
    """A value as text, e.g. '100kN', '60e3', 'ft': a pint quantity, or BadInput saying what a
    value of `unit` looks like."""
    try:
        q = UREG.Quantity(text.strip())
        if isinstance(q, pint.Quantity) and isinstance(q.magnitude, (int, float)):
            return q
    except (pint.errors.PintError, ValueError, TypeError, AttributeError, SyntaxError):
        pass
    example = unit.kind[1] or "a number"
    raise BadInput(f"{option} {text!r} is not a number or a quantity (e.g. {example})")


def convert(text, unit, bare, option):
    """`text` in `unit` (a Unit): a bare number is in `bare` (a Unit, the option's own). Returns
    (the value in `unit`, how it was read: '' for a bare number already in `unit`, else e.g.
    '100 kN → 100000 N')."""
    q = quantity(text, unit, option)
    if q.dimensionless and angle_exponent(q.units) == 0:
        q = q.magnitude * bare.pint
        given = f"{_number(q.magnitude)} {bare.text}" if bare.text != unit.text else ""
    else:
        given = f"{_number(q.magnitude)} {q.units:~C}"
    if dimension(q.units) != dimension(unit.pint):
        what, _ = kind(q.units)
        expected, example = unit.kind
        hint = f" (e.g. {example})" if example else ""
        raise BadInput(f"{option} {given or text} is {what}, expected {expected}{hint}")
    value = unit.number(q)
    if not math.isfinite(value):
        raise BadInput(f"{option} {text!r} is not a finite number")
    return value, (f"{given} → {_number(value)} {unit.text}" if given else "")


DIMENSIONLESS = Unit("1", UREG.Unit("dimensionless"))


def _number(x):
    return f"{x:.10g}"


class Value(float):
    """A number parsed from the command line, with how it was read ('' if as given)."""

    def __new__(cls, value, read=""):
        v = super().__new__(cls, value)
        v.read = read
        return v


def option(unit, bare=None, minimum=None, inclusive=False):
    """An argparse type: text in `unit` (SI), a bare number in `bare` (default: `unit`), at least
    `minimum` (above it unless `inclusive`). The value keeps how it was read, for the echo."""
    unit = Unit(unit)
    bare = Unit(bare) if bare else unit

    def parse(text):
        try:
            value, read = convert(text, unit, bare, "")
        except BadInput as e:
            raise argparse.ArgumentTypeError(str(e).strip()) from None
        if minimum is not None and (value < minimum or (value == minimum and not inclusive)):
            sign = ">=" if inclusive else ">"
            raise argparse.ArgumentTypeError(
                f"{read or text.strip()}: must be {sign} {_number(minimum)} {unit.text}"
            )
        return Value(value, read)

    parse.__name__ = f"value in {bare.text}"  # argparse names the type in its own messages
    return parse

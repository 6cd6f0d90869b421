"""Field units on the command line: each value converted to the SI unit the FMU takes, against
the units' definitions (NIST SP 811: 1 in = 0.0254 m, 1 ft = 0.3048 m, 1 lbf = 4.4482216152605
N, 1 US gal = 3.785411784 L, 1 lb = 0.45359237 kg; 1 rpm = 2π/60 rad/s; specific gravity: water
at 1000 kg/m³), a bare number in the option's own unit, and the wrong dimension refused."""

import math

import pytest

from drillstring import units
from drillstring.fmu import BadInput, Model

LBF = 4.4482216152605  # N
# (text, SI unit, bare unit, the value in SI from the definitions above)
CASES = [
    ("120rpm", "rad/s", "rad/s", 120 * 2 * math.pi / 60),
    ("30", "rad/s", "rpm", 30 * 2 * math.pi / 60),
    ("100kN", "N", "N", 100e3),
    ("100", "N", "kN", 100e3),
    ("60e3", "N", "N", 60e3),
    ("22.5klbf", "N", "N", 22.5e3 * LBF),
    ("25m/h", "m/s", "m/s", 25 / 3600),
    ("9.625in", "m", "m", 9.625 * 0.0254),
    ("ft", "m", "m", 0.3048),
    ("1.2sg", "kg/m^3", "kg/m^3", 1200.0),
    ("10ppg", "kg/m^3", "kg/m^3", 10 * 0.45359237 / 3.785411784e-3),
    ("10kN*m", "N*m", "N*m", 10e3),
    ("7400 lbf*ft", "N*m", "N*m", 7400 * LBF * 0.3048),
    ("5min", "s", "s", 300.0),
    ("2.5", "s", "s", 2.5),
]


@pytest.mark.parametrize("text, unit, bare, expected", CASES)
def test_a_value_with_a_unit_is_converted_to_si(text, unit, bare, expected):
    value, read = units.convert(text, units.Unit(unit), units.Unit(bare), "--x:")
    assert value == pytest.approx(expected, rel=1e-12)
    # Echoed unless given as a bare number of the unit used.
    assert (read == "") == (text in ("60e3", "2.5")), read


WRONG = [
    ("60 m", "N", "--wob: 60 m is a length, expected a force (e.g. 100kN)"),
    ("2Hz", "rad/s", "--wob: 2 Hz is a frequency, expected an angular velocity (e.g. 120rpm)"),
    ("3 rad", "s", "--wob: 3 rad is an angle, expected a time (e.g. 20s)"),
    ("100kN", "m/s", "--wob: 100 kN is a force, expected a velocity (e.g. 25m/h)"),
    ("lots", "N", "--wob: 'lots' is not a number or a quantity (e.g. 100kN)"),
    ("1e999", "N", "--wob: '1e999' is not a finite number"),
]


@pytest.mark.parametrize("text, unit, message", WRONG)
def test_the_wrong_dimension_is_one_line_naming_both(text, unit, message):
    with pytest.raises(BadInput) as e:
        units.convert(text, units.Unit(unit), units.Unit(unit), "--wob:")
    assert str(e.value) == message


def test_an_option_type_checks_its_minimum():
    seconds = units.option("s", minimum=0.0)
    assert seconds("2min") == 120.0 and seconds("2min").read == "2 min → 120 s"
    assert seconds("3").read == ""
    for text in ("0", "-1s"):
        with pytest.raises(Exception, match="must be > 0 s"):
            seconds(text)


def test_start_values_take_units_by_the_modeldescription(fmu_path):
    """--start's units come from modelDescription.xml's BaseUnit exponents: each Real variable
    takes a value of its own dimension, bare numbers in its SI unit, as before."""
    model = Model(fmu_path)
    assert model.parse("wob_setpoint", "22.5klbf", "--start") == pytest.approx(22.5e3 * LBF)
    assert model.parse("wob_setpoint", "60e3", "--start") == 60e3
    assert model.parse("top_drive_speed", "120rpm", "--start") == pytest.approx(4 * math.pi)
    assert model.parse("mud_density", "1.2sg", "--start") == pytest.approx(1200.0)
    assert model.parse("ssi_window", "1min", "--start") == 60.0
    assert model.conversions == [
        f"wob_setpoint = 22.5 klbf → {22.5e3 * LBF:.10g} N",
        f"top_drive_speed = 120 rpm → {4 * math.pi:.10g} rad/s",
        "mud_density = 1.2 sg → 1200 kg/m3",
        "ssi_window = 1 min → 60 s",
    ]
    with pytest.raises(BadInput, match="wob_setpoint = 60 m is a length, expected a force"):
        model.parse("wob_setpoint", "60m", "--start")
    # The range is checked in SI: 1 rpm below zero is outside top_drive_speed's [0, ...].
    with pytest.raises(BadInput, match="is outside"):
        model.parse("top_drive_speed", "-1rpm", "--start")

"""The two ways a command ends early (bad input: status 2; a failed run: status 1), and the
names a bad name may have meant."""

import difflib


class BadInput(ValueError):
    """A value on the command line the FMU would refuse: one line, named, said before any run."""


class Failed(RuntimeError):
    """A run the FMU refused or could not complete: one line, the FMU's own reason."""


def near(name, choices):
    """'; did you mean X?' for the choices nearest `name`, or ''."""
    close = difflib.get_close_matches(name, choices, n=3)
    return f"; did you mean {' or '.join(close)}?" if close else ""


def not_one_of(name, choices):
    return f"{name!r} is not one of {', '.join(choices)}{near(name, choices)}"

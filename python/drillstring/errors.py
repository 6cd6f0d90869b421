"""The two ways a command ends early: bad input (status 2) and a failed run (status 1)."""


class BadInput(ValueError):
    """A value on the command line the FMU would refuse: one line, named, said before any run."""


class Failed(RuntimeError):
    """A run the FMU refused or could not complete: one line, the FMU's own reason."""

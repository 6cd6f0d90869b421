"""Drillstring.fmu's tools: the FMU helper, signal tools, the paper's cases, the study engine and
the `drillstring` command."""

import os

# The commands write figures to files, never to a screen (and CI has none).
os.environ.setdefault("MPLBACKEND", "Agg")

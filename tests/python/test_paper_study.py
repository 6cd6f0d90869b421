"""The study's string modes by transfer matrices (python/drillstring/paper_study.py), against the
closed forms of a uniform bar cut into pieces: fixed-free, fixed-fixed, and fixed with a spring
at the bit, whose characteristic equation E A k cos(kL) + k_f sin(kL) = 0 is solved here by
bisection in each of its branches."""

import math

import pytest

from drillstring import paper_study

LENGTH, EA, RHO_A = 1000.0, 1e9, 40.0  # m, N, kg/m: c = 5000 m/s
C = math.sqrt(EA / RHO_A)


def pieces(parts=3):
    """The bar as `parts` equal pieces, in the study's layout (length, G J, I_rho, E A, rho A)."""
    return [(LENGTH / parts, 1.0, 1.0, EA, RHO_A)] * parts


def spring_root(kf, j):
    """The j-th (1-based) root of E A k cos(kL) + k_f sin(kL) = 0 in Hz: x = kL lies in
    ((j - 1/2) pi, j pi), where the function changes its sign once."""

    def g(x):
        return EA * x / LENGTH * math.cos(x) + kf * math.sin(x)

    lo, hi = (j - 0.5) * math.pi, j * math.pi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if (g(mid) > 0) == (g(lo) > 0) else (lo, mid)
    return 0.5 * (lo + hi) / LENGTH * C / (2.0 * math.pi)


def test_a_free_bit_gives_the_quarter_wave_series():
    f = paper_study.bar_modes(pieces(), 2, 3, 4, f_max=10.0)
    expected = [(2 * j - 1) * C / (4.0 * LENGTH) for j in range(1, 5)]
    assert f == pytest.approx(expected, rel=1e-9)


def test_a_stiff_bit_spring_gives_the_half_wave_series():
    f = paper_study.bar_modes(pieces(), 2, 3, 3, bit_stiffness=1e14, f_max=10.0)
    expected = [j * C / (2.0 * LENGTH) for j in range(1, 4)]
    assert f == pytest.approx(expected, rel=1e-6)


@pytest.mark.parametrize("kf", [1e5, 1e6, 2.5e7])
def test_a_bit_spring_matches_the_characteristic_equation(kf):
    f = paper_study.bar_modes(pieces(), 2, 3, 4, bit_stiffness=kf, f_max=10.0)
    assert f == pytest.approx([spring_root(kf, j) for j in range(1, 5)], rel=1e-9)

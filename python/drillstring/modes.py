"""Torsional modes of the default string on the meshes of the convergence study (1D torsion).

Why does the ~50 Hz bit vibration of the 47.5 m mesh vanish on a 12 m mesh? Linear-θ elements
with a consistent mass pass torsional waves only below f_c = sqrt(3) c / (pi L_e): a mode of the
short-element BHA bottom above the cut-off of the long elements above it stays trapped at the bit.

Model: the sections of resources/default_scenario.json, top node fixed (the top drive), bit end
free; modes by dense Cholesky of M and numpy.linalg.eigh. Meshes: uniform (src/string.rs
`MeshRule::uniform`) and files of element lengths (m, one a line, top to bit, e.g. printed by the
Rust code).

drillstring modes [--lengths [LABEL=]FILE ...] [--out DIR] [--figure PNG]   (DIR, default
out/mesh_modes, gets report.txt; the figure goes to docs/figures/mesh_modes.png)
"""

import math
import pathlib

import matplotlib.pyplot as plt
import numpy as np

from . import cases
from .fmu import BadInput

FIGURE = cases.RESOURCES.parent / "docs" / "figures" / "mesh_modes.png"
MESHES = [47.5, 24.0, 12.0, 6.0]  # max_element_length (m) of the study
REFERENCE = 2.0  # m: the reference mesh (3125 elements; 1 m, 6246, takes minutes in dense eigh)
NAME0, NAME_REF = f"{MESHES[0]:g} m", f"reference {REFERENCE:g} m"  # the trapping mesh; reference
TOL = 1e-3  # m: a lengths file's total, and its element ends at the section boundaries
BAND = (20.0, 120.0)  # Hz: the modes listed
BOTTOM = 60.0  # m above the bit: the bit's share of a mode's kinetic energy
LOCALIZED = 0.5  # share of the kinetic energy in the bottom that flags a mode as localized
TARGET, NEAR = 50.0, 2.0  # Hz: the vibration seen at the bit; the reference modes shown near it
BETA_K, ALPHA_M = 5e-5, 0.017  # s, 1/s: Rayleigh damping (the FMU's defaults)
FREQS = np.arange(20.0, 120.0, 0.02)  # Hz: the bit receptance
SOLVE_CHECK = [45.0, 50.0, 100.0]  # Hz: the receptance also by numpy.linalg.solve
SWEEP = [47.5, 42.0, 40.0, 36.0, 35.0, 33.0, 30.0, 27.0, 24.0]  # max_element_length (m)
RULE_LENGTHS = [6.0, 12.0, 24.0, 35.0, 47.5]  # m: the element lengths of the rule's zones
LINES = []  # the report


def out(text=""):
    """Print a report line and keep it for DIR/report.txt."""
    print(text)
    LINES.append(text)


def load_sections():
    """The string table (top to bit) with G = E / (2 (1 + nu)), J = pi/32 (od^4 - id^4) and the
    torsional wave speed c = sqrt(GJ / I_rho)."""
    sc = cases.scenario("I")
    g = sc["material"]["youngs_modulus"] / (2.0 * (1.0 + sc["material"]["poisson_ratio"]))
    sections = [
        {
            "name": s["name"],
            "length": s["length"],
            "irho": s["inertia_per_length"],
            "gj": g * math.pi / 32.0 * (s["od"] ** 4 - s["id"] ** 4),
        }
        for s in sc["string"]
    ]
    return [s | {"c": math.sqrt(s["gj"] / s["irho"])} for s in sections], sc["bit_depth"]


def cutoff(c, le):
    """Cut-off of a linear-θ consistent-mass chain: f_c = sqrt(3) c / (pi L_e) (kL_e = pi)."""
    return math.sqrt(3.0) * c / (math.pi * le)


def uniform_lengths(sections, max_len):
    """ceil(length / max_element_length) equal elements per section (src/string.rs's guard)."""
    ns = [max(1, math.ceil(s["length"] / max_len - 1e-9)) for s in sections]
    return [s["length"] / n for s, n in zip(sections, ns, strict=True) for _ in range(n)]


def graded_rule(d, c, beta=BETA_K):
    """The longest element at distance d above the bit that still passes every frequency whose
    wave matters there: a wave reflected at d returns attenuated by e^(-2d/δ), δ = 2c/(β ω²);
    asking 2d/δ >= π (round trip e^-π ≈ 4 %; also the modal overlap of the region below d,
    c/(2d) <= 2ζf) gives f(d) = sqrt(c / (4π β d)), and f_c(L_e) >= f(d) gives
    L_e <= sqrt(3) c / (π f(d)) = (2 sqrt(3) / sqrt(π)) sqrt(c β d). Returns (f(d), L_e)."""
    f = math.sqrt(c / (4.0 * math.pi * beta * d))
    return f, math.sqrt(3.0) * c / (math.pi * f)


def mesh(sections, le, bit_md):
    """Element lengths, GJ, I_rho, section index and node md, top to bit; each element takes the
    properties of the section it lies in. Checks that the lengths add up to the string and that
    no element straddles a section boundary (within TOL)."""
    le = np.asarray(le, dtype=float)
    bounds = np.concatenate([[0.0], np.cumsum([s["length"] for s in sections])])
    if le.size == 0 or le.min() <= 0.0 or abs(le.sum() - bounds[-1]) > TOL:
        raise ValueError(
            f"{le.size} element lengths (each must be > 0) add up to "
            f"{le.sum():.6f} m, not the string's {bounds[-1]:.6f} m"
        )
    nodes = np.concatenate([[0.0], np.cumsum(le)])
    sec = np.clip(np.searchsorted(bounds, 0.5 * (nodes[:-1] + nodes[1:])) - 1, 0, len(sections) - 1)
    for i in np.flatnonzero((nodes[:-1] < bounds[sec] - TOL) | (nodes[1:] > bounds[sec + 1] + TOL)):
        raise ValueError(
            f"element {i + 1} ({nodes[i]:.3f}-{nodes[i + 1]:.3f} m from the top) "
            f"straddles a boundary of section {sec[i]} ({sections[sec[i]]['name']})"
        )
    return {
        "le": le,
        "section": sec,
        "gj": np.array([sections[k]["gj"] for k in sec]),
        "irho": np.array([sections[k]["irho"] for k in sec]),
        "node_md": bit_md - bounds[-1] + nodes,
        "bit_md": bit_md,
    }


def assemble(m):
    """Dense K, M of the free nodes 1..N (node 0 held): element stiffness GJ/L_e [[1, -1],
    [-1, 1]], consistent mass I_rho L_e/6 [[2, 1], [1, 2]] (θ linear, src/beam/shape.rs)."""
    ke, me = m["gj"] / m["le"], m["irho"] * m["le"] / 6.0
    k = np.diag(np.r_[ke, 0] + np.r_[0, ke]) - np.diag(ke, 1) - np.diag(ke, -1)
    mm = np.diag(2 * (np.r_[me, 0] + np.r_[0, me])) + np.diag(me, 1) + np.diag(me, -1)
    return k[1:, 1:], mm[1:, 1:]


def modes(m):
    """All modes of K x = λ M x by M = L Lᵀ (Cholesky), eigh(L⁻¹ K L⁻ᵀ), x = L⁻ᵀ y (xᵀ M x = 1).
    Keeps λ and the bit entries of all modes, the band's f (Hz), nodal θ (node 0 held at 0) and
    energy share in the bottom, and checks: the band's largest |Kx - λMx| / |Kx|, and the
    receptance's largest relative difference to numpy.linalg.solve at SOLVE_CHECK."""
    k, mm = assemble(m)
    li = np.linalg.inv(np.linalg.cholesky(mm))
    lam, y = np.linalg.eigh(li @ k @ li.T)
    x = li.T @ y
    f = np.sqrt(np.abs(lam)) / (2.0 * math.pi)
    band = (f >= BAND[0]) & (f < BAND[1])
    xb, kx = x[:, band], k @ x[:, band]
    res = np.linalg.norm(kx - lam[band] * (mm @ xb), axis=0) / np.linalg.norm(kx, axis=0)
    r = {
        "m": m,
        "lam": lam,
        "bit2": x[-1] ** 2,
        "f": f[band],
        "rel": res.max(),
        "theta": np.pad(xb, ((1, 0), (0, 0))),
    }
    r["share"] = energy_below(m, r["theta"])
    e_bit = np.eye(1, len(k), len(k) - 1)[0]
    direct = [
        abs(np.linalg.solve(k * (1 + 1j * w * BETA_K) + mm * (1j * w * ALPHA_M - w * w), e_bit)[-1])
        for w in 2.0 * math.pi * np.array(SOLVE_CHECK)
    ]
    r["solve"] = np.max(np.abs(bit_receptance(r, SOLVE_CHECK) / direct - 1.0))
    return r


def energy_below(m, theta, depth=BOTTOM):
    """Share of the kinetic energy ∫ ½ I_rho θ² ds within `depth` of the bit, per mode. Element e:
    ½ θ_eᵀ (I_rho L_e/6 [[2, 1], [1, 2]]) θ_e = ½ I_rho L_e/3 (a² + ab + b²) (the same integral);
    a partly covered element is integrated exactly over its covered part (Simpson: exact for θ²
    with θ linear)."""
    a, b = theta[:-1], theta[1:]
    il = (m["irho"] * m["le"])[:, None]
    u0 = np.clip((m["bit_md"] - depth - m["node_md"][:-1]) / m["le"], 0.0, 1.0)[:, None]
    at = [a + (b - a) * u for u in (u0, 0.5 * (u0 + 1.0))]  # θ at the covered part's start, middle
    part = il * (1.0 - u0) / 6.0 * (at[0] ** 2 + 4.0 * at[1] ** 2 + b * b)
    return part.sum(axis=0) / (il / 3.0 * (a * a + a * b + b * b)).sum(axis=0)


def bit_receptance(r, freqs, alpha=ALPHA_M, beta=BETA_K):
    """|θ_bit / T_bit|(f) (rad/(N m)) of a torque at the bit with Rayleigh C = α M + β K: the
    M-normalized modes diagonalize K + iωC - ω²M, so H(ω) = Σ_j x_j,bit² / (λ_j - ω² +
    iω(α + β λ_j)) over all modes (exact)."""
    lam = r["lam"]
    return np.array(
        [
            abs(np.sum(r["bit2"] / (lam - w * w + 1j * w * (alpha + beta * lam))))
            for w in 2.0 * math.pi * np.asarray(freqs, dtype=float)
        ]
    )


def dispersion(k_le):
    """Linear-θ consistent-mass chain: (ω L_e / c)² = 6 (1 - cos kL_e) / (2 + cos kL_e)."""
    return np.sqrt(6.0 * (1.0 - np.cos(k_le)) / (2.0 + np.cos(k_le)))


def evanescence(f, c, le):
    """Attenuation per element κL_e above the cut-off: cos kL_e = (6 - 2Ω²)/(6 + Ω²) < -1,
    Ω = ω L_e / c, θ_{j+1} = -e^{-κL_e} θ_j with cosh κL_e = -cos kL_e (0 below the cut-off)."""
    x = (6.0 - 2.0 * (2.0 * math.pi * f * le / c) ** 2) / (6.0 + (2.0 * math.pi * f * le / c) ** 2)
    return math.acosh(-x) if x < -1.0 else 0.0


def longest(m, k, where=True):
    """The longest element of section k on mesh m (m), among `where`; 0 if none."""
    return float(np.max(m["le"][(m["section"] == k) & where], initial=0.0))


def report_modes(sections, name, r):
    """One mesh's modes in the band; the localized ones with the chains above they cannot pass."""
    m = r["m"]
    out(
        f"## Mesh {name}: {len(m['le'])} elements; {len(r['f'])} modes {BAND[0]:g}-{BAND[1]:g} "
        f"Hz, f (share of kinetic energy within {BOTTOM:g} m of the bit; * > {LOCALIZED:.0%})"
    )
    out(
        f"check: max |Kx - λMx| / |Kx| {r['rel']:.1e}; receptance by the modal sum / by "
        f"numpy.linalg.solve at {SOLVE_CHECK} Hz - 1: max {r['solve']:.1e}"
    )
    cells = [
        f"{f:7.2f}({s:4.0%}){'*' if s > LOCALIZED else ' '}"
        for f, s in zip(r["f"], r["share"], strict=True)
    ]
    for i in range(0, len(cells), 10):
        out(" ".join(cells[i : i + 10]))
    above = m["node_md"][1:] <= m["bit_md"] - BOTTOM + 1e-9
    chains = [
        (s["name"], le, cutoff(s["c"], le))
        for k, s in enumerate(sections)
        if s["length"] >= 100.0 and (le := longest(m, k, above)) > 0.0
    ]
    out(
        "cut-offs of the chains above the bottom (longest element): "
        + ", ".join(f"{n} {le:.2f} m {fc:.1f} Hz" for n, le, fc in chains)
    )
    loc = [
        (f, s, ", ".join(f"{n} {le:.1f} m ({fc:.1f} Hz)" for n, le, fc in chains if f > fc))
        for f, s in zip(r["f"], r["share"], strict=True)
        if s > LOCALIZED
    ]
    j = np.argmax(r["share"])
    out(
        "localized: "
        + (
            "; ".join(
                f"{f:.2f} Hz ({s:.0%}, "
                + (f"trapped by {b})" if b else "below every cut-off above)")
                for f, s, b in loc
            )
            or "none"
        )
        + f"; max share {r['share'][j]:.1%} at {r['f'][j]:.2f} Hz\n"
    )


def report_trapped(sections, r0, rr):
    """The mode nearest TARGET on NAME0 and the reference's modes near it. Returns its index."""
    m0, th0 = r0["m"], r0["theta"]
    i0 = int(np.argmin(np.abs(r0["f"] - TARGET)))
    ft, v = r0["f"][i0], th0[::-1, i0] / th0[np.argmax(np.abs(th0[:, i0])), i0]
    out(f"## The mode nearest {TARGET:g} Hz on the {NAME0} mesh")
    out(f"f = {ft:.2f} Hz, share within {BOTTOM:g} m of the bit {r0['share'][i0]:.1%}")
    out(
        "shape θ/θ_peak at distance above the bit (m): "
        + ", ".join(
            f"{d:.1f}: {a:+.2f}" for d, a in zip(m0["bit_md"] - m0["node_md"][::-1][:16], v[:16])
        )
    )
    out(
        "share within d of the bit: "
        + ", ".join(
            f"{d:g} m {energy_below(m0, th0[:, [i0]], d)[0]:.1%}" for d in [100.0, 216.2, 400.0]
        )
    )
    out("evanescent decay per element κL_e at this frequency (|θ| falls by e^-κL_e per element):")
    for k in sorted(set(m0["section"][m0["le"] > 20.0])):
        s, le = sections[k], longest(m0, k)
        kl = evanescence(ft, s["c"], le)
        out(
            f"  {s['name']} {s['length']:g} m: L_e {le:.2f} m, f_c {cutoff(s['c'], le):.1f} Hz, "
            f"κL_e {kl:.2f}{' (propagating)' if kl == 0.0 else ''}; f_c = {ft:.2f} Hz at L_e "
            f"{cutoff(s['c'], ft):.1f} m"
        )
    near = np.abs(rr["f"] - ft) <= NEAR
    fr, shr = rr["f"][near], rr["share"][near]
    out(
        f"{NAME_REF} within ±{NEAR:g} Hz of {ft:.2f} Hz: {near.sum()} modes, spacing "
        f"{np.mean(np.diff(fr)):.3f} Hz, share within {BOTTOM:g} m {shr.min():.1%}-{shr.max():.1%}"
    )
    out("  " + "  ".join(f"{f:.2f}({s:.1%})" for f, s in zip(fr, shr, strict=True)) + "\n")
    return i0


def report_tables(sections, bit_md, results, curves):
    """The max_element_length sweep; the bit receptance against the reference: the peak near
    TARGET and the rms bit speed under a white bit torque, sqrt(∫ |ω H|² df / ∫ |ω H_ref|² df)
    per band; the attenuation by β_k (ζ = β ω/2, decay ζω/c per metre); the graded-mesh rule."""
    out(
        f"## Sweep of max_element_length: f_c of the chains above the bottom, localized modes"
        f" (> {LOCALIZED:.0%} within {BOTTOM:g} m)\n| max L_e (m) | collar 126 m: L_e / f_c | "
        "HWDP: L_e / f_c | DP 4745 m: L_e / f_c | localized modes (share) |\n|---|---|---|---|---|"
    )
    for h in SWEEP:
        r = modes(mesh(sections, uniform_lengths(sections, h), bit_md))
        les = [(longest(r["m"], k), sections[k]["c"]) for k in (5, 2, 1)]
        out(
            f"| {h:g} | "
            + " | ".join(f"{le:.1f} / {cutoff(ck, le):.1f}" for le, ck in les)
            + " | "
            + (
                ", ".join(
                    f"{f:.2f} Hz ({s:.0%})"
                    for f, s in zip(r["f"], r["share"], strict=True)
                    if s > LOCALIZED
                )
                or "none"
            )
            + " |"
        )
    bands = [(20.0, 120.0), (40.0, 60.0), (60.0, 120.0)]
    out(
        f"\n## Bit receptance |θ_bit/T_bit| with Rayleigh α = {ALPHA_M:g} 1/s, β = {BETA_K:g} s:"
        f" peak {TARGET - 5:g}-{TARGET + 5:g} Hz and rms of |ω H| per band, / reference"
    )
    out(
        f"| mesh | elements | peak {TARGET - 5:g}-{TARGET + 5:g} Hz at f | peak / ref | "
        + " | ".join(f"rms {lo:g}-{hi:g} Hz / ref" for lo, hi in bands)
        + " |"
    )
    out("|---|---|---|---|" + "---|" * len(bands))
    near, hr = np.flatnonzero(np.abs(FREQS - TARGET) <= 5.0), curves[NAME_REF]
    for name, h in curves.items():
        j = near[np.argmax(h[near])]
        rms = [
            np.sqrt(np.sum((FREQS * h)[b] ** 2) / np.sum((FREQS * hr)[b] ** 2))
            for b in ((FREQS >= lo) & (FREQS < hi) for lo, hi in bands)
        ]
        out(
            f"| {name} | {len(results[name]['m']['le'])} | {h[j]:.2e} at {FREQS[j]:.2f} Hz | "
            f"{h[j] / hr[near].max():.2f} | " + " | ".join(f"{x:.2f}" for x in rms) + " |"
        )
    c = sections[1]["c"]
    out(f"\n## Spatial attenuation by Rayleigh β_k = {BETA_K:g} s (c = {c:.0f} m/s, drill pipe)")
    out("| f (Hz) | ζ = β ω/2 | decay ζω/c (1/m) | e-folding (m) |\n|---|---|---|---|")
    for f, w in ((f, 2.0 * math.pi * f) for f in [25.0, 50.0, 100.0, 200.0]):
        out(
            f"| {f:g} | {BETA_K * w / 2:.4f} | {BETA_K * w * w / (2 * c):.2e} | "
            f"{2 * c / (BETA_K * w * w):.0f} |"
        )
    out(
        "\n## Graded-mesh rule: at distance d above the bit, f(d) = sqrt(c/(4π β d)) (round trip "
        "e^-π), L_e <= sqrt(3) c / (π f(d))"
    )
    out(
        f"max L_e = {graded_rule(1.0, c)[1]:.3f} sqrt(d) (m), so L_e is allowed from d = π L_e² /"
        " (12 c β): "
        + ", ".join(
            f"{h:g} m from {math.pi * h * h / (12 * c * BETA_K):.0f} m" for h in RULE_LENGTHS
        )
    )
    out("| d (m) | f(d) (Hz) | max L_e (m) |\n|---|---|---|")
    for d in [60.0, 250.0, 500.0, 1000.0, 2000.0, 3000.0, 3700.0, 6245.0]:
        out("| {:g} | {:.0f} | {:.1f} |".format(d, *graded_rule(d, c)))
    out()


def plot(sections, results, curves, i0, picks, figure=FIGURE):
    """The figure: dispersion of the drill pipe chains, mode shapes, bit receptance."""
    plt.rcParams["axes.titlesize"] = 10
    fig, (ax, bx, cx) = plt.subplots(1, 3, figsize=(17, 4.8))
    c, kmax = sections[1]["c"], math.pi / longest(results["12 m"]["m"], 1)
    ax.plot([0, kmax], [0, c * kmax / (2 * math.pi)], "k--", lw=1, label="exact ω = c k")
    for name, col in [(NAME0, "C3"), ("12 m", "C0")]:
        le = longest(results[name]["m"], 1)
        kk = np.linspace(0.0, math.pi / le, 200)
        ax.plot(
            kk,
            c / le * dispersion(kk * le) / (2 * math.pi),
            col,
            label=f"{name} mesh (L_e {le:.2f} m)",
        )
        ax.axhline(cutoff(c, le), color=col, ls=":", lw=1, label=f"f_c {cutoff(c, le):.1f} Hz")
    ax.axhline(TARGET, color="C2", lw=1, label=f"{TARGET:g} Hz")
    ax.set(
        xlabel="wavenumber k (rad/m)",
        ylabel="frequency (Hz)",
        xlim=(0, kmax),
        ylim=(0, 1.1 * cutoff(c, math.pi / kmax)),
        title=f"drill pipe chain (c = {c:.0f} m/s): linear θ, consistent mass",
    )
    r0, rr = results[NAME0], results[NAME_REF]
    ft, bd = r0["f"][i0], r0["m"]["bit_md"]
    near = np.flatnonzero(np.abs(rr["f"] - ft) <= NEAR)
    label = f"{NAME_REF}: {len(near)} modes {ft - NEAR:.0f}-{ft + NEAR:.0f} Hz"
    bx.semilogy(
        rr["m"]["node_md"],
        np.abs(rr["theta"][:, near]),
        color="0.6",
        lw=0.7,
        label=[label] + ["_"] * (len(near) - 1),
    )
    bx.semilogy(
        r0["m"]["node_md"],
        np.abs(r0["theta"][:, i0]),
        "C3o-",
        ms=3,
        label=f"{NAME0} mesh: {ft:.2f} Hz",
    )
    bx.axvspan(bd - BOTTOM, bd, color="C1", alpha=0.15, label=f"bottom {BOTTOM:g} m")
    bx.set(
        xlim=(bd - 600.0, bd),
        ylim=(1e-4, 1.0),
        xlabel="measured depth (m)",
        ylabel="|θ| (mode normalized to θᵀMθ = 1)",
        title="the trapped mode vs the reference modes near it",
    )
    for name, col in zip(picks, ["C3", "C1", "C0", "C4", "C5", "C6"], strict=False):
        cx.semilogy(FREQS, curves[name], color=col, lw=0.9, label=name)
    cx.semilogy(FREQS, curves[NAME_REF], color="k", lw=1.4, label=NAME_REF)
    cx.axvline(TARGET, color="C2", lw=0.5, ls=":")
    cx.set(
        xlabel="frequency (Hz)",
        ylabel="|θ_bit / T_bit| (rad/(N m))",
        title=f"bit receptance, Rayleigh α = {ALPHA_M:g} 1/s, β = {BETA_K:g} s",
    )
    for a, loc in [(ax, "upper left"), (bx, "upper left"), (cx, "upper right")]:
        a.legend(loc=loc, fontsize=8)
    fig.tight_layout()
    figure.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(figure, dpi=130)


def main(args, model=None):
    sections, bit_md = load_sections()
    meshes = {f"{h:g} m": mesh(sections, uniform_lengths(sections, h), bit_md) for h in MESHES}
    for spec in args.lengths:
        label, _, file = spec.rpartition("=")
        try:
            lengths = [float(t) for t in pathlib.Path(file).read_text().split()]
            meshes[label or pathlib.Path(file).stem] = mesh(sections, lengths, bit_md)
        except (OSError, ValueError) as e:
            raise BadInput(f"--lengths {spec}: {e}") from None
    files = list(meshes)[len(MESHES) :]
    meshes[NAME_REF] = mesh(sections, uniform_lengths(sections, REFERENCE), bit_md)
    results = {n: modes(m) for n, m in meshes.items()}
    out(
        f"Reference: the uniform {REFERENCE:g} m mesh ({len(meshes[NAME_REF]['le'])} elements)."
        + "".join(f" --lengths {s}." for s in args.lengths)
        + "\n"
    )
    out("## Sections: c (m/s), and L_e (m) / f_c (Hz) of the longest element per mesh")
    out("| # | section | length | c | " + " | ".join(results) + " |")
    out("|---|---|---|---|" + "---|" * len(results))
    for k, s in enumerate(sections):
        les = [m["le"][m["section"] == k] for m in meshes.values()]
        out(
            f"| {k} | {s['name']} | {s['length']:g} | {s['c']:.0f} | "
            + " | ".join(
                (f"{e.max():.2f}" if np.ptp(e) < 1e-6 else f"{e.min():.2f}-{e.max():.2f}")
                + f" / {cutoff(s['c'], e.max()):.0f}"
                for e in les
            )
            + " |"
        )
    out()
    for name, r in results.items():
        report_modes(sections, name, r)
    i0 = report_trapped(sections, results[NAME0], results[NAME_REF])
    curves = {n: bit_receptance(r, FREQS) for n, r in results.items()}
    report_tables(sections, bit_md, results, curves)
    outdir = pathlib.Path(args.out)
    outdir.mkdir(parents=True, exist_ok=True)
    (outdir / "report.txt").write_text("\n".join(LINES) + "\n")
    figure = pathlib.Path(args.figure)
    plot(sections, results, curves, i0, [NAME0, *files, "12 m", "6 m"], figure)
    print(f"wrote {outdir / 'report.txt'} and {figure}")
    return 0

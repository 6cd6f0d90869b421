"""The study of docs/paper_cases.md (`drillstring study`): the paper's findings under the
default bit law and the options that might explain the ellipse effect.

Each run is Drillstring.fmu from t = 0 to the horizon, one case (I: circle, II and III: the
elliptical bottom) with one option (a scenario change and/or FMI parameters) in one
realization (the communication step: the error-controlled steps end on different points, so
round-off differences grow as they would from a perturbed start). The runs go through the study
engine (Dask), cached in OUT/runs/KEY.npz with the contact profile KEY_profile.csv; a cached run
is not repeated. OUT/report_numbers.md gets every table of docs/paper_cases.md, OUT/*.png its
figures.
"""

import json
import pathlib

import matplotlib.pyplot as plt
import numpy as np
from tqdm import tqdm

from . import cases, study
from .fmu import Model
from .signal import RPM, peak, spectrum

CASE_FILES = {c: f for c, (f, _) in cases.CASES.items()}
DEPTHS = cases.DEPTHS
SKIP = 2.0  # s left out of spectra and amplitudes: the start
# Communication steps of the realizations (s).
REALIZATIONS = [2e-3, 2.5e-3, 4e-3]
# Stiffer contact: k = 1e9 N/m^1.5, Hunt-Crossley damping for a restitution e_r = 0.5 at a
# closing speed v = 0.1 m/s, c_HC = 3 k (1 - e_r^2) / (4 v) (Lankarani and Nikravesh).
STIFF_K = 1e9
STIFF_HC = 3.0 * STIFF_K * (1.0 - 0.5**2) / (4.0 * 0.1)
IMBALANCE_M = 1e-3  # eccentricity of every drill collar (m)
GAUGE_M = 2.0  # gauge section above the bit (m)
DEVIATION_WINDOW = (120.0, 130.0)  # s: the bit's offset from the path compared between cases


def with_imbalance(sc):
    for s in sc["string"]:
        if s["name"] == "drill collar":
            s["eccentricity"] = IMBALANCE_M
    return sc


# name: (what, scenario change, FMI parameters)
OPTIONS = {
    "default": ("as specified", lambda sc: sc, {}),
    "paper_search": (
        "the paper's ellipse search",
        lambda sc: {**sc, "contact": {**sc.get("contact", {}), "ellipse_search": "paper"}},
        {},
    ),
    "rest": ("start at rest", lambda sc: {**sc, "start": "rest"}, {}),
    "gauge": (f"{GAUGE_M:g} m gauge section", lambda sc: {**sc, "gauge_length": GAUGE_M}, {}),
    "imbalance": (f"{IMBALANCE_M * 1e3:g} mm collar imbalance", with_imbalance, {}),
    "stiff": (
        "stiff Hunt-Crossley contact",
        lambda sc: sc,
        {"contact_stiffness": STIFF_K, "contact_damping": 0.0, "contact_hc_damping": STIFF_HC},
    ),
}
OUTPUTS = [
    "bit_axial_velocity",
    "bit_angular_velocity",
    "bit_depth",
    "hole_depth",
    "bit_north",
    "bit_east",
    "bit_tvd",
    "weight_on_bit",
    "surface_torque",
    "max_contact_force",
    "max_penetration",
    "steps_taken",
]
OUTPUTS += [
    f"sensor{k}_{c}"
    for k in range(1, 5)
    for c in ["axial_velocity", "lateral_velocity_n1", "lateral_velocity_n2", "angular_velocity"]
]


def key(case, option, realization):
    return f"{case}_{option}_r{realization}"


def plan(horizon, matrix_horizon, realization_horizon, best=None):
    """The runs, (case, option, realization, horizon), in the order they are worth having: the
    three cases over the full horizon, each option on Cases I and II over the matrix's horizon
    (the stiff contact, the slowest, last), the default's further realizations over theirs."""
    runs = [(c, "default", 0, horizon) for c in CASE_FILES]
    for option in ["paper_search", "rest", "gauge", "imbalance"]:
        # The paper's search changes nothing in a circle: Case I is the default's.
        cases = ["II"] if option == "paper_search" else ["I", "II"]
        runs += [(c, option, 0, matrix_horizon) for c in cases]
    runs += [(c, "default", k, realization_horizon) for k in (1, 2) for c in ("I", "II")]
    if best not in (None, "default"):
        cases = ["II"] if best == "paper_search" else ["I", "II"]
        runs += [(c, best, k, realization_horizon) for k in (1, 2) for c in cases]
    runs += [(c, "stiff", 0, matrix_horizon) for c in ("II", "I")]
    return runs


def scenario_file(out, case, option):
    sc = cases.scenario(case)
    sc = OPTIONS[option][1](sc)
    path = out / "scenarios" / f"{case}_{option}.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(sc, indent=1))
    return path


def runs(out, plan_rows):
    """The plan as the engine's runs: the case's scenario with the option's change, the paper's
    sensor depths, the option's parameters; every output the report reads, and the profile."""
    out_runs = []
    for case, option, realization, horizon in plan_rows:
        values = {
            "config_file": str(scenario_file(out, case, option)),
            **cases.sensor_starts(),
            **OPTIONS[option][2],
        }
        out_runs.append(
            study.Run(
                key(case, option, realization),
                values,
                horizon,
                REALIZATIONS[realization],
                tuple(OUTPUTS),
                profile=True,
            )
        )
    return out_runs


def run_matrix(args, out):
    todo = runs(out, plan(args.horizon, args.matrix_horizon, args.realization_horizon, args.best))
    if args.only is not None:
        todo = [r for r in todo if r.key in args.only]
    print(f"{len(todo)} runs in the plan ({sum(r.horizon for r in todo):g} simulated s)")

    def finished(run, result):
        status = f"FAILED: {result['error']}" if result["error"] else "done"
        tqdm.write(f"  {run.key}: {status} ({result['wall']:.0f} s wall)")

    study.run_all(args.fmu, todo, out / "runs", args.scheduler, args.workers, True, finished)


def path_tangent(sc, md):
    """The planned path's tangent at md: the scenario's survey is one constant-curvature arc."""
    s1 = sc["survey"][-1]
    inc = np.radians(s1["inc_deg"]) * min(md, s1["md"]) / s1["md"]
    azi = np.radians(s1["azi_deg"])
    return np.array([np.sin(inc) * np.cos(azi), np.sin(inc) * np.sin(azi), np.cos(inc)])


def failed_at(out, case, option, realization=0):
    """The time a run ended with an error (its last output), or None if it did not."""
    r = study.load(out / "runs", key(case, option, realization))
    if r is None or not r.get("error") or "time" not in r:
        return None
    return float(r["time"][-1])


def load(out, case, option, realization, horizon):
    """A run's outputs up to `horizon` (None if it has not run that long)."""
    r = study.load(out / "runs", key(case, option, realization))
    if r is None or r.get("error") or r["time"][-1] < 0.999 * horizon:
        return None
    keep = r["time"] <= horizon + 1e-9
    return {n: (v[keep] if isinstance(v, np.ndarray) else v) for n, v in r.items()}


def metrics(out, case, option, realization, horizon):
    k = key(case, option, realization)
    r = load(out, case, option, realization, horizon)
    if r is None:
        return None
    # The profile holds the maxima of the whole run: of a longer run than the horizon, the
    # contact rows below are over the whole run (said in the report).
    prof = np.genfromtxt(out / "runs" / f"{k}_profile.csv", delimiter=",", names=True)
    t = r["time"]
    m = {
        "wall": float(r["wall"]) * horizon / float(r["horizon"]),
        "horizon": horizon,
        "run_horizon": float(r["horizon"]),
    }
    f, a = spectrum(t, r["bit_axial_velocity"] * 1e3, SKIP)
    m["axial_peak"], m["axial_peak_f"] = peak(f, a)
    # The same over the run's second half, the settled state (a run passes through stick-slip
    # into whirl or rattle, and the whole run's spectrum mixes them).
    second_half = t >= 0.5 * horizon
    f, a = spectrum(t[second_half], r["bit_axial_velocity"][second_half] * 1e3, SKIP)
    m["axial_late"], m["axial_late_f"] = peak(f, a)
    keep = t >= SKIP
    ax = r["bit_axial_velocity"][keep] * 1e3
    m["axial_half_pp"] = 0.5 * (ax.max() - ax.min())
    f, a = spectrum(t, r["bit_angular_velocity"] * RPM, SKIP)
    m["spin_peak"], m["spin_peak_f"] = peak(f, a)
    m["spin_011"], m["spin_011_f"] = peak(f, a, 0.09, 0.13)
    spin = r["bit_angular_velocity"][keep] * RPM
    m["stuck"] = float(np.mean(spin < 5.0))
    m["mean_rpm"] = float(spin.mean())
    for i, d in enumerate(DEPTHS, 1):
        n1, n2 = (
            r[f"sensor{i}_lateral_velocity_n1"] * 1e3,
            r[f"sensor{i}_lateral_velocity_n2"] * 1e3,
        )
        m[f"lat_max_{i}"] = float(np.max(np.hypot(n1, n2)[keep]))
        m[f"lat_n1_peak_{i}"], m[f"lat_n1_f_{i}"] = peak(*spectrum(t, n1, SKIP))
        m[f"lat_n2_peak_{i}"], m[f"lat_n2_f_{i}"] = peak(*spectrum(t, n2, SKIP))
    # The BHA's lateral motion at the deepest sensor (6175 m, inside the elliptical section): its
    # dominant frequency, and the principal axes of its lateral velocity over the run (aspect 1:
    # a circular whirl; large: a planar rattle along one axis, e.g. the ellipse's major axis).
    m["lat_f_4"] = m["lat_n1_f_4"] if m["lat_n1_peak_4"] >= m["lat_n2_peak_4"] else m["lat_n2_f_4"]
    m["axial_over_lateral_f"] = m["axial_peak_f"] / m["lat_f_4"]
    lam, vec = np.linalg.eigh(
        np.cov(
            np.stack(
                [r["sensor4_lateral_velocity_n1"][keep], r["sensor4_lateral_velocity_n2"][keep]]
            )
        )
    )
    m["orbit_aspect"] = float(np.sqrt(lam[1] / lam[0]))
    m["orbit_axis"] = float(np.degrees(np.arctan2(vec[1, 1], vec[0, 1])) % 180.0)
    # Anywhere along the string, from the output over time: of a run truncated to the horizon too.
    m["force_max"] = 1e-3 * float(np.max(r["max_contact_force"]))
    m["pen_max"] = 1e3 * float(np.max(r["max_penetration"]))
    below = prof["md"] > 5900.0
    m["force_below"] = 1e-3 * np.max(prof["max_contact_force"][below])
    m["force_above"] = 1e-3 * np.max(prof["max_contact_force"][~below])
    m["pen_below"] = 1e3 * np.max(prof["max_penetration"][below])
    m["advance"] = 1e3 * (r["bit_depth"][-1] - r["bit_depth"][0])
    # The drilled trajectory: the bit centre's offset from the planned path, averaged over the
    # last 10 s (the whirl within the clearance averages out), mm.
    sc = cases.scenario(case)
    tan = path_tangent(sc, float(r["bit_depth"][0]))
    p = np.stack([r["bit_north"], r["bit_east"], r["bit_tvd"]], axis=1)
    d = p - p[0]
    lateral = d - np.outer(d @ tan, tan)
    late = t >= t[-1] - 10.0
    m["dev_end"] = 1e3 * lateral[late].mean(axis=0)
    m["dev_n"], m["dev_e"] = m["dev_end"][0], m["dev_end"][1]
    # The same over 120-130 s, the window the findings compare (kept from the runs made before the
    # hole below the scenario's bottom had a wall, whose bit hung free after about 134 s).
    window = (t >= DEVIATION_WINDOW[0]) & (t <= DEVIATION_WINDOW[1])
    m["dev"] = 1e3 * lateral[window].mean(axis=0) if window.any() else m["dev_end"]
    m["dev_w_n"], m["dev_w_e"] = m["dev"][0], m["dev"][1]
    m["excursion"] = 1e3 * float(np.max(np.linalg.norm(lateral, axis=1)))
    gap = (r["hole_depth"] - r["bit_depth"]) * 1e3
    m["gap_start"], m["gap_end"] = float(gap[t <= 1.0].mean()), float(gap[t >= t[-1] - 1.0].mean())
    m["steps"] = float(r["steps_taken"][-1])
    return m


def string_pieces(case="I"):
    """The string's sections, top to bit, as uniform pieces (length, G J, I_rho, E A, rho A)."""
    sc = cases.scenario(case)
    e = sc.get("material", {}).get("youngs_modulus", 210e9)
    nu = sc.get("material", {}).get("poisson_ratio", 0.3)
    g = e / (2.0 * (1.0 + nu))
    pieces = []
    for s in sc["string"]:
        area = np.pi / 4.0 * (s["od"] ** 2 - s.get("id", 0.0) ** 2)
        polar = np.pi / 32.0 * (s["od"] ** 4 - s.get("id", 0.0) ** 4)
        rho = 7850.0
        pieces.append(
            (
                s["length"],
                g * polar,
                s.get("inertia_per_length", rho * polar),
                e * area,
                s.get("mass_per_length", rho * area),
            )
        )
    return pieces


def bar_modes(pieces, stiff, inertia, n, bit_stiffness=0.0, f_max=4.0):
    """First n natural frequencies (Hz, up to f_max) of uniform pieces (tuples holding length,
    then the stiffness at index `stiff` + 1 and the inertia per length at `inertia` + 1) by
    transfer matrices: top fixed (the top drive's speed and the block's position are
    prescribed); at the bit a spring of `bit_stiffness` (N/m or N·m/rad; 0: the bit free)."""

    def end_load(w):
        # State (displacement, force) from the top (0, 1) to the bit, where the spring's
        # reaction balances the force: N + k u = 0 (w a number or an array).
        u, force = np.zeros_like(w), np.ones_like(w)
        for length, *p in pieces:
            s, rho = p[stiff], p[inertia]
            kk = w * np.sqrt(rho / s)
            c, sn = np.cos(kk * length), np.sin(kk * length)
            u, force = c * u + sn / (s * kk) * force, -s * kk * sn * u + c * force
        return force + bit_stiffness * u

    w = np.linspace(1e-3, 2 * np.pi * f_max, 10000 * int(np.ceil(f_max)))
    v = end_load(w)
    out = []
    for i in np.nonzero(np.sign(v[:-1]) != np.sign(v[1:]))[0]:
        lo, hi = w[i], w[i + 1]
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if np.sign(end_load(mid)) == np.sign(end_load(lo)):
                lo = mid
            else:
                hi = mid
        out.append(0.5 * (lo + hi) / (2 * np.pi))
    return out[:n]


def torsional_and_axial_modes(case="I", n=3):
    """First natural frequencies (Hz) of the string, torsion and axial, top fixed, bit free."""
    pieces = string_pieces(case)
    return bar_modes(pieces, 0, 1, n), bar_modes(pieces, 2, 3, n)


def spread(values, fmt="{:.3g}"):
    vals = [v for v in values if v is not None]
    if not vals:
        return "–"
    if len(vals) == 1:
        return fmt.format(vals[0])
    return f"{fmt.format(vals[0])} [{fmt.format(min(vals))}–{fmt.format(max(vals))}]"


def findings(mi, mii):
    """The paper's findings, each True/False for one pair (Case I, Case II) of runs."""
    if mi is None or mii is None:
        return None
    extra = float(np.linalg.norm(mii["dev"] - mi["dev"]))
    return {
        "x3 axial peak": mii["axial_peak"] / mi["axial_peak"] >= 2.0,
        "x3 axial peak, second half": mii["axial_late"] / mi["axial_late"] >= 2.0,
        "lower contact force below 5900 m": mii["force_max"] < mi["force_max"],
        "1.6 mm extra lateral deviation": 0.5 <= extra <= 5.0,
        "0.110 Hz spin peak only in the circle": mi["spin_011"] >= 2.0 * mii["spin_011"]
        and abs(mi["spin_011_f"] - 0.110) <= 0.015,
    }


FINDINGS = [
    "x3 axial peak",
    "x3 axial peak, second half",
    "lower contact force below 5900 m",
    "1.6 mm extra lateral deviation",
    "0.110 Hz spin peak only in the circle",
]


def summary(lines, full, get, best, torsion, horizons):
    """The page's lead table: paper | ours (default) | ours (best option) | robust?"""
    n = len(REALIZATIONS)

    def cell(option, fn, fmt="{:.3g}"):
        pair = lambda g, k: (g("I", option, k), g("II", option, k))  # noqa: E731
        first = pair(full, 0)
        whole = fn(*first) if all(first) else None
        cut = spread([fn(*pair(get, k)) if all(pair(get, k)) else None for k in range(n)], fmt)
        if horizons[0] == horizons[1]:
            return cut
        return f"{'–' if whole is None else fmt.format(whole)} ({horizons[1]:g} s: {cut})"

    def robust(option, name):
        pairs = [findings(get("I", option, k), get("II", option, k)) for k in range(n)]
        done = [p[name] for p in pairs if p is not None]
        if not done:
            return "–"
        if len(done) < n:
            return f"holds in {sum(done)} of the {len(done)} realizations run (of {n})"
        word = (
            "robust: holds" if all(done) else ("robust: fails" if not any(done) else "not robust")
        )
        return f"{word} ({sum(done)}/{n})"

    extra = lambda a, b: float(np.linalg.norm(b["dev"] - a["dev"]))  # noqa: E731
    # fmt: off
    rows = [
        ("bit axial velocity, spectral peak, Case I (mm/s)", "4", lambda a, b: a["axial_peak"], None),
        ("the same, Case II (mm/s)", "12", lambda a, b: b["axial_peak"], None),
        ("ratio II/I", "3", lambda a, b: b["axial_peak"] / a["axial_peak"], "x3 axial peak"),
        ("the same over the run's second half, Case I (mm/s)", "–", lambda a, b: a["axial_late"], None),
        ("  Case II (mm/s)", "–", lambda a, b: b["axial_late"], None),
        ("  ratio II/I", "3", lambda a, b: b["axial_late"] / a["axial_late"], "x3 axial peak, second half"),
        ("largest contact force below 5900 m, I / II (kN); ellipse lower?", "lower in II",
         lambda a, b: b["force_max"] - a["force_max"], "lower contact force below 5900 m"),
        ("extra lateral deviation of the bit, II − I (mm; 120–130 s, of a run shorter than 130 s its last 10 s)",
         "1.6", extra,
         "1.6 mm extra lateral deviation"),
        ("bit speed amplitude near 0.110 Hz, I (rpm)", "peak, I only",
         lambda a, b: a["spin_011"], "0.110 Hz spin peak only in the circle"),
        ("  the same, II (rpm)", "none", lambda a, b: b["spin_011"], None),
        ("  its frequency, I (Hz)", "0.110", lambda a, b: a["spin_011_f"], None),
        ("bit advance, I (mm)", "≈ 700", lambda a, b: a["advance"], None),
        ("why: the BHA's lateral orbit aspect at 6175 m, I (1 = circular whirl)", "–",
         lambda a, b: a["orbit_aspect"], None),
        ("  the same, II", "–", lambda a, b: b["orbit_aspect"], None),
        ("  II: bit axial peak frequency / lateral peak frequency at 6175 m", "–",
         lambda a, b: b["axial_over_lateral_f"], None),
    ]
    # fmt: on
    best_name = OPTIONS[best][0] if best in OPTIONS else "–"
    lines += [
        "## Summary",
        "",
        f"First torsional mode of the string (transfer matrices, top fixed, bit free): {torsion[0]:.4f} Hz.",
        (
            f"Cells: r0 [min–max over the realizations r0–r2], over {horizons[0]:g} s"
            if horizons[0] == horizons[1]
            else f"Cells: r0 over {horizons[0]:g} s (over the first {horizons[1]:g} s: r0 [min–max over the "
            "realizations r0–r2])"
        )
        + "; the contact row gives II − I (negative: lower in the ellipse).",
        "",
        (
            f"| quantity | paper | ours (default) | ours ({best_name}) | robust? (default; {best_name}) |"
            if best
            else "| quantity | paper | ours (default) | robust? |"
        ),
        "|---|---|---|---|---|" if best else "|---|---|---|---|",
    ]
    for label, paper, fn, name in rows:
        if not best:
            rob = "" if name is None else robust("default", name)
            lines.append(f"| {label} | {paper} | {cell('default', fn)} | {rob} |")
            continue
        rob = "" if name is None else f"{robust('default', name)}; {robust(best, name)}"
        lines.append(f"| {label} | {paper} | {cell('default', fn)} | {cell(best, fn)} | {rob} |")
    lines.append("")


def report(out, args):
    def collect(horizon):
        have = {}
        for case in CASE_FILES:
            for option in OPTIONS:
                for k in range(len(REALIZATIONS)):
                    m = metrics(out, case, option, k, horizon)
                    if m is not None:
                        have[(case, option, k)] = m

        def get(c, o, k=0):
            # The paper's search changes nothing in a circle: Case I is the default's.
            o = "default" if (c, o) == ("I", "paper_search") else o
            return have.get((c, o, k))

        return get

    full, get = collect(args.horizon), collect(args.matrix_horizon)
    # The realizations' comparison over their horizon, r0 cut there too.
    spread_get = collect(args.realization_horizon)
    torsion, axial = torsional_and_axial_modes()
    kf = float(Model(args.fmu).variables["bit_kf"].start)
    on_bottom = bar_modes(string_pieces("I"), 2, 3, 8, bit_stiffness=kf)
    lines = [
        "# The paper's findings under the default bit law (generated by drillstring study)",
        "",
        f"The three cases over {args.horizon:g} s (r0), the matrix over the first "
        f"{args.matrix_horizon:g} s, the realizations (the summary's ranges and the robustness) over the "
        f"first {args.realization_horizon:g} s; spectra and amplitudes after the first {SKIP:g} s; "
        f"realizations r0, r1, r2: communication steps {', '.join(f'{x * 1e3:g}' for x in REALIZATIONS)} ms. "
        "Contact maxima along the string (profile) are over each run's whole length; "
        "'largest contact force' in the matrix is the output max_contact_force's maximum over the horizon.",
        "",
        f"First torsional modes of the string (top fixed, bit free): "
        f"{', '.join(f'{x:.4f}' for x in torsion)} Hz; axial: {', '.join(f'{x:.3f}' for x in axial)} Hz.",
        f"Axial modes with the bit on the formation (top fixed, the bit on k_f = {kf:.3g} N/m, "
        f"the parameter bit_kf): {', '.join(f'{x:.3f}' for x in on_bottom)} Hz.",
        "",
    ]

    def table(title, rows, cols):
        lines.extend(
            [
                f"## {title}",
                "",
                "| quantity | " + " | ".join(c[0] for c in cols) + " |",
                "|---|" + "---|" * len(cols),
            ]
        )
        for label, fn, fmt in rows:
            cells = []
            for _, runs in cols:
                cells.append(spread([fn(m) if m is not None else None for m in runs], fmt))
            lines.append(f"| {label} | " + " | ".join(cells) + " |")
        lines.append("")

    realizations = lambda c, o, g=get: [g(c, o, k) for k in range(len(REALIZATIONS))]  # noqa: E731
    rows = [
        ("bit axial velocity: spectral peak (mm/s)", lambda m: m["axial_peak"], "{:.3g}"),
        ("  at (Hz)", lambda m: m["axial_peak_f"], "{:.3g}"),
        ("the same over the run's second half (mm/s)", lambda m: m["axial_late"], "{:.3g}"),
        ("  at (Hz)", lambda m: m["axial_late_f"], "{:.3g}"),
        ("bit axial velocity: half peak-to-peak (mm/s)", lambda m: m["axial_half_pp"], "{:.3g}"),
        ("bit speed: spectral peak (rpm)", lambda m: m["spin_peak"], "{:.3g}"),
        ("  at (Hz)", lambda m: m["spin_peak_f"], "{:.3g}"),
        ("bit speed: largest amplitude in 0.09–0.13 Hz (rpm)", lambda m: m["spin_011"], "{:.3g}"),
        ("  at (Hz)", lambda m: m["spin_011_f"], "{:.3g}"),
        ("time stuck (bit < 5 rpm)", lambda m: 100 * m["stuck"], "{:.2g} %"),
        ("largest contact force below 5900 m (kN)", lambda m: m["force_below"], "{:.3g}"),
        ("largest contact force above 5900 m (kN)", lambda m: m["force_above"], "{:.3g}"),
        ("largest penetration below 5900 m (mm)", lambda m: m["pen_below"], "{:.3g}"),
        ("bit advance (mm)", lambda m: m["advance"], "{:.3g}"),
        ("bit off the planned path at the end, north (mm)", lambda m: m["dev_n"], "{:.3g}"),
        ("  east (mm)", lambda m: m["dev_e"], "{:.3g}"),
        ("bit off the planned path at 120–130 s, north (mm)", lambda m: m["dev_w_n"], "{:.3g}"),
        ("  east (mm)", lambda m: m["dev_w_e"], "{:.3g}"),
        ("bit's largest lateral excursion (mm)", lambda m: m["excursion"], "{:.3g}"),
        ("6175 m: lateral spectral peak at (Hz)", lambda m: m["lat_f_4"], "{:.3g}"),
        (
            "6175 m: lateral orbit aspect (1 = circular whirl)",
            lambda m: m["orbit_aspect"],
            "{:.3g}",
        ),
        ("6175 m: the orbit's long axis from N1 (deg)", lambda m: m["orbit_axis"], "{:.0f}"),
        (
            "bit axial peak frequency / 6175 m lateral peak frequency",
            lambda m: m["axial_over_lateral_f"],
            "{:.3g}",
        ),
        (
            "hole depth − bit depth, first / last second (mm)",
            lambda m: m["gap_end"] - m["gap_start"],
            "{:+.3g}",
        ),
        ("wall time (s)", lambda m: m["wall"], "{:.0f}"),
    ]
    rows_matrix = [row for row in rows if "5900" not in row[0]] + [
        ("largest contact force (kN)", lambda m: m["force_max"], "{:.3g}"),
        ("largest penetration (mm)", lambda m: m["pen_max"], "{:.3g}"),
    ]
    table(
        f"The three cases over {args.horizon:g} s, default (r0)",
        rows,
        [(f"Case {c}", [full(c, "default", 0)]) for c in CASE_FILES],
    )
    table(
        f"The default over {args.realization_horizon:g} s: r0 [min–max over r0, r1, r2]",
        rows_matrix,
        [(f"Case {c}", realizations(c, "default", spread_get)) for c in CASE_FILES],
    )
    lat_rows = []
    for i, d in enumerate(DEPTHS, 1):
        lat_rows += [
            (
                f"{d:.0f} m: largest lateral speed (mm/s)",
                lambda m, i=i: m[f"lat_max_{i}"],
                "{:.3g}",
            ),
            (f"{d:.0f} m: N1 spectral peak (mm/s)", lambda m, i=i: m[f"lat_n1_peak_{i}"], "{:.3g}"),
            (f"{d:.0f} m: N1 peak at (Hz)", lambda m, i=i: m[f"lat_n1_f_{i}"], "{:.3g}"),
            (f"{d:.0f} m: N2 spectral peak (mm/s)", lambda m, i=i: m[f"lat_n2_peak_{i}"], "{:.3g}"),
        ]
    table(
        f"Lateral velocities at the paper's depths over {args.horizon:g} s, default (r0)",
        lat_rows,
        [(f"Case {c}", [full(c, "default", 0)]) for c in CASE_FILES],
    )

    summary(lines, full, spread_get, args.best, torsion, (args.horizon, args.realization_horizon))
    # The matrix: Case II over Case I per option.
    lines += [
        f"## The experiment matrix over {args.matrix_horizon:g} s: Case I / Case II per option (r0)",
        "",
        "| option | axial peak I / II (mm/s) | II/I | largest contact force I / II (kN) | "
        "extra lateral deviation II − I at 120–130 s (mm) | 0.09–0.13 Hz spin amplitude I / II (rpm) | "
        "stuck I / II | findings reproduced |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for option, (what, _, _) in OPTIONS.items():
        mi, mii = get("I", option), get("II", option)
        if mi is None or mii is None:

            def state(c, m):
                t = failed_at(out, c, option)
                return (
                    "ran (below)"
                    if m is not None
                    else f"fmi2Error at t = {t:.2f} s"
                    if t is not None
                    else "not run"
                )

            states = [
                (c, state(c, m))
                for c, m in (("I", mi), ("II", mii))
                if not (c, option) == ("I", "paper_search")
            ]
            why = "; ".join(f"Case {c}: {w}" for c, w in states)
            lines.append(f"| {what} | – | – | – | – | – | – | {why} |")
            continue
        fd = findings(mi, mii)
        extra = float(np.linalg.norm(mii["dev"] - mi["dev"]))
        yes = ", ".join(name for name in FINDINGS if fd[name]) or "none"
        lines.append(
            f"| {what} | {mi['axial_peak']:.3g} / {mii['axial_peak']:.3g} | "
            f"{mii['axial_peak'] / mi['axial_peak']:.2f} | {mi['force_max']:.3g} / {mii['force_max']:.3g} | "
            f"{extra:.3g} | {mi['spin_011']:.3g} / {mii['spin_011']:.3g} | "
            f"{100 * mi['stuck']:.2g} % / {100 * mii['stuck']:.2g} % | {yes} |"
        )
    lines.append("")
    # Robustness of the findings over the realizations of the default.
    lines += [
        f"## The findings over the realizations (default, {args.realization_horizon:g} s)",
        "",
        "| finding holds | "
        + " | ".join(f"r{k}" for k in range(len(REALIZATIONS)))
        + " | robust (the same in all) |",
        "|---|" + "---|" * (len(REALIZATIONS) + 1),
    ]
    pairs = [
        findings(spread_get("I", "default", k), spread_get("II", "default", k))
        for k in range(len(REALIZATIONS))
    ]
    for name in FINDINGS:
        cells = ["–" if p is None else ("yes" if p[name] else "no") for p in pairs]
        done = [p for p in pairs if p is not None]
        robust = (
            "–"
            if not done
            else f"{len(done)} of {len(REALIZATIONS)} run"
            if len(done) < len(REALIZATIONS)
            else "yes"
            if len({p[name] for p in done}) == 1
            else "no"
        )
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {robust} |")
    ratios = [
        spread_get("II", "default", k)["axial_peak"] / spread_get("I", "default", k)["axial_peak"]
        for k in range(len(REALIZATIONS))
        if spread_get("I", "default", k) and spread_get("II", "default", k)
    ]
    lines += [
        "",
        f"Axial spectral peak II/I over the realizations: {', '.join(f'{x:.2f}' for x in ratios)}.",
        "",
    ]
    table(
        f"Each option over {args.matrix_horizon:g} s (r0)",
        rows_matrix,
        [
            (f"{c} {o}", [get(c, o)])
            for o in OPTIONS
            if o != "default"
            for c in ("I", "II")
            if not (c, o) == ("I", "paper_search")
        ],
    )
    (out / "report_numbers.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    figures(out, get)


def save(fig, axes, path, dpi=90, fontsize=8):
    """Grid and legend on every panel, then the figure to path."""
    for a in np.ravel(axes):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=fontsize)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def figure_mechanism(out, data, orbit=(150.0, 152.0)):
    """The ellipse's mechanism: per case, the spectra of the bit's axial velocity and of the
    lateral velocity at 6175 m (the bit's axial peak at twice the lateral one), and the lateral
    velocity's orbit at 6175 m over two seconds of the late run."""
    fig, ax = plt.subplots(2, len(data), figsize=(5 * len(data), 8), squeeze=False)
    for j, (c, r) in enumerate(data.items()):
        t = r["time"]
        keep = t >= SKIP
        f, a = spectrum(t[keep], r["bit_axial_velocity"][keep] * 1e3, SKIP)
        ax[0][j].semilogy(f, a, lw=0.6, label="bit axial velocity")
        for n in ("n1", "n2"):
            f, a = spectrum(t[keep], r[f"sensor4_lateral_velocity_{n}"][keep] * 1e3, SKIP)
            ax[0][j].semilogy(f, a, lw=0.6, label=f"6175 m lateral {n.upper()}")
        ax[0][j].set(
            title=f"Case {c}",
            xlabel="frequency (Hz)",
            ylabel="amplitude (mm/s)",
            xlim=(0, 20),
            ylim=(1e-3, None),
        )
        w = (t >= orbit[0]) & (t <= orbit[1])
        ax[1][j].plot(
            r["sensor4_lateral_velocity_n1"][w] * 1e3,
            r["sensor4_lateral_velocity_n2"][w] * 1e3,
            lw=0.6,
            label=f"6175 m, {orbit[0]:g}–{orbit[1]:g} s",
        )
        ax[1][j].set(
            xlabel="lateral velocity along N1 (mm/s)", ylabel="along N2 (mm/s)", aspect="equal"
        )
    save(fig, ax, out / "study_mechanism.png", fontsize=7)


def figures(out, get):
    loaded = {c: study.load(out / "runs", key(c, "default", 0)) for c in CASE_FILES}
    data = {c: r for c, r in loaded.items() if r is not None and not r["error"]}
    if not data:
        return
    # Figs 19 and 21: the bit's axial and angular velocity spectra.
    fig, ax = plt.subplots(2, 2, figsize=(14, 8))
    for c, r in data.items():
        t = r["time"]
        ax[0][0].plot(t, r["bit_axial_velocity"] * 1e3, lw=0.4, label=f"Case {c}")
        f, a = spectrum(t, r["bit_axial_velocity"] * 1e3, SKIP)
        ax[0][1].plot(f, a, lw=0.7, label=f"Case {c}")
        ax[1][0].plot(t, r["bit_angular_velocity"] * RPM, lw=0.4, label=f"Case {c}")
        f, a = spectrum(t, r["bit_angular_velocity"] * RPM, SKIP)
        ax[1][1].plot(f, a, lw=0.7, label=f"Case {c}")
    ax[0][0].set(xlabel="time (s)", ylabel="bit axial velocity (mm/s)")
    ax[0][1].set(xlabel="frequency (Hz)", ylabel="amplitude (mm/s)", xlim=(0, 20))
    ax[1][0].set(xlabel="time (s)", ylabel="bit speed (rpm)")
    ax[1][1].set(xlabel="frequency (Hz)", ylabel="amplitude (rpm)", xlim=(0, 1))
    ax[1][1].axvline(0.110, color="k", ls=":", lw=0.8, label="0.110 Hz (paper)")
    save(fig, ax, out / "study_bit_spectra.png")
    figure_mechanism(out, data)
    # Figs 9-12: lateral velocities at the four depths.
    fig, ax = plt.subplots(len(DEPTHS), 2, figsize=(14, 3 * len(DEPTHS)), squeeze=False)
    for i, d in enumerate(DEPTHS, 1):
        for j, comp in enumerate(["lateral_velocity_n1", "lateral_velocity_n2"]):
            for c, r in data.items():
                f, a = spectrum(r["time"], r[f"sensor{i}_{comp}"] * 1e3, SKIP)
                ax[i - 1][j].plot(f, a, lw=0.6, label=f"Case {c}")
            ax[i - 1][j].set(
                title=f"{d:.0f} m, {comp.replace('_', ' ')}",
                xlabel="frequency (Hz)",
                ylabel="amplitude (mm/s)",
                xlim=(0, 5),
            )
    save(fig, ax, out / "study_lateral_spectra.png", dpi=80)
    # Figs 15-17: contact force and penetration along the string.
    fig, ax = plt.subplots(1, 2, figsize=(12, 6), sharey=True)
    for c in data:
        prof = np.genfromtxt(
            out / "runs" / f"{key(c, 'default', 0)}_profile.csv", delimiter=",", names=True
        )
        ax[0].plot(
            np.maximum(prof["max_contact_force"], 0) * 1e-3, prof["md"], lw=0.8, label=f"Case {c}"
        )
        ax[1].plot(prof["max_penetration"] * 1e3, prof["md"], lw=0.8, label=f"Case {c}")
    ax[0].set(xlabel="largest contact force (kN)", ylabel="measured depth (m)")
    ax[1].set(xlabel="largest penetration (mm; < 0: the smallest gap)", xlim=(-20, None))
    ax[0].invert_yaxis()
    save(fig, ax, out / "study_contact_profile.png", fontsize=10)
    # Figs 22-23: the drilled trajectory, the bit centre off the planned path.
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for c, r in data.items():
        sc = cases.scenario(c)
        tan = path_tangent(sc, float(r["bit_depth"][0]))
        p = np.stack([r["bit_north"], r["bit_east"], r["bit_tvd"]], axis=1)
        d = p - p[0]
        lateral = (d - np.outer(d @ tan, tan)) * 1e3
        ax[0].plot(lateral[:, 1], lateral[:, 0], lw=0.4, label=f"Case {c}")
        ax[1].plot(r["time"], lateral[:, 0], lw=0.5, label=f"Case {c}")
        ax[2].plot(r["time"], (d @ tan) * 1e3, lw=0.7, label=f"Case {c}")
    ax[0].set(xlabel="east off the path (mm)", ylabel="north off the path (mm)", aspect="equal")
    ax[1].set(xlabel="time (s)", ylabel="north off the path (mm)")
    ax[2].set(xlabel="time (s)", ylabel="advance along the path (mm)")
    save(fig, ax, out / "study_trajectory.png")
    # The matrix: the axial spectral peak per option and case.
    fig, ax = plt.subplots(figsize=(10, 4))
    names = list(OPTIONS)
    for j, c in enumerate(["I", "II"]):
        vals = [get(c, o)["axial_peak"] if get(c, o) else np.nan for o in names]
        ax.bar(np.arange(len(names)) + 0.4 * j, vals, width=0.4, label=f"Case {c}")
    ax.set_xticks(
        np.arange(len(names)) + 0.2, [OPTIONS[o][0] for o in names], rotation=15, fontsize=8
    )
    ax.set_ylabel("bit axial velocity spectral peak (mm/s)")
    save(fig, ax, out / "study_matrix.png", fontsize=10)


def main(args, model=None):
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    run_matrix(args, out)
    report(out, args)

"""The paper's Cases I-III through Drillstring.fmu in fmpy: velocity histories and spectra at the
paper's depths and at the bit, contact/friction/penetration maxima along the string, the drilled
trajectory, a time-step study, and a markdown report beside the paper's numbers.

python python/run_cases.py --fmu Drillstring.fmu --horizon 200 --out out/cases

With --matrix: the study of docs/paper_cases.md instead (paper_study.py): Cases I-III with the
default bit law, each option of the experiment matrix on Cases I and II, three realizations of
the default and of the best option, every number of the page's tables and its figures:

python python/run_cases.py --matrix --horizon 200 --realization-horizon 200 --workers 2 \
    --out out/paper_study
"""

import argparse
import json
import pathlib
import sys
import time

import fmpy
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

CASES = {
    "I": ("", "circular open hole"),
    "II": ("case2.json", "elliptical bottom 150 m, major axis at 0°"),
    "III": ("case3.json", "elliptical bottom 150 m, major axis at 90°"),
}
DEPTHS = [2726.0, 4627.0, 6017.0, 6175.0]
PAPER_BIT_AXIAL_MM_S = {"I": 4.0, "II": 12.0, "III": 14.0}
RPM = 30.0 / np.pi


def progress_bar(label, horizon):
    started = time.time()
    state = {"shown": -1}

    def step(t, recorder):
        frac = min(1.0, t / horizon)
        pct = int(frac * 100)
        if pct != state["shown"] and (pct % 2 == 0 or pct == 100):
            state["shown"] = pct
            bar = "#" * (pct // 2) + "-" * (50 - pct // 2)
            wall = time.time() - started
            sys.stdout.write(f"\r  {label} [{bar}] {pct:3d} %  t = {t:7.2f} s  wall {wall:7.1f} s")
            sys.stdout.flush()
        return True

    return step


def simulate(fmu, config, horizon, interval, out, label, bit_law, step=None):
    profile = out / f"{label}_profile.csv"
    # The bit law is an FMI parameter, not a scenario key (docs/fmi.md).
    start = {"config_file": config, "profile_file": str(profile), "bit_law": bit_law}
    if step is not None:
        start["internal_step"] = step
    for k, d in enumerate(DEPTHS, 1):
        start[f"sensor_depth_{k}"] = d
    md = fmpy.read_model_description(fmu)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    r = fmpy.simulate_fmu(fmu, stop_time=horizon, output_interval=interval, start_values=start,
                          output=outputs, step_finished=progress_bar(label, horizon))
    print()
    fmpy.util.write_csv(str(out / f"{label}.csv"), r)
    prof = np.genfromtxt(profile, delimiter=",", names=True)
    return r, prof


def spectrum(t, x):
    x = np.asarray(x) - np.mean(x)
    dt = t[1] - t[0]
    amp = 2.0 * np.abs(np.fft.rfft(x * np.hanning(len(x)))) / (0.5 * len(x))
    return np.fft.rfftfreq(len(x), dt), amp


def signals(r):
    """(label, series) per location: the four sensors and the bit."""
    out = []
    for k, d in enumerate(DEPTHS, 1):
        out.append((f"{d:.0f} m", {
            "axial": r[f"sensor{k}_axial_velocity"],
            "lateral N1": r[f"sensor{k}_lateral_velocity_n1"],
            "lateral N2": r[f"sensor{k}_lateral_velocity_n2"],
            "angular": r[f"sensor{k}_angular_velocity"],
        }))
    out.append(("bit", {"axial": r["bit_axial_velocity"], "angular": r["bit_angular_velocity"]}))
    return out


def plot_case(name, r, out, skip):
    t = r["time"]
    keep = t >= skip
    locs = signals(r)
    fig, ax = plt.subplots(len(locs), 4, figsize=(17, 3 * len(locs)), squeeze=False)
    figs, axs = plt.subplots(len(locs), 4, figsize=(17, 3 * len(locs)), squeeze=False)
    for i, (where, series) in enumerate(locs):
        for j, comp in enumerate(["axial", "lateral N1", "lateral N2", "angular"]):
            a, b = ax[i][j], axs[i][j]
            if comp not in series:
                a.axis("off")
                b.axis("off")
                continue
            scale, unit = (RPM, "rpm") if comp == "angular" else (1e3, "mm/s")
            a.plot(t, series[comp] * scale, lw=0.6)
            a.set_title(f"Case {name}, {where}: {comp}", fontsize=9)
            a.set_ylabel(unit)
            f, amp = spectrum(t[keep], series[comp][keep] * scale)
            b.plot(f, amp, lw=0.7)
            b.set_xlim(0, 30)
            b.set_title(f"spectrum, {where}: {comp}", fontsize=9)
            b.set_ylabel(f"amplitude ({unit})")
        ax[i][0].set_xlabel("time (s)")
        axs[i][0].set_xlabel("frequency (Hz)")
    fig.tight_layout()
    fig.savefig(out / f"case{name}_velocities.png", dpi=90)
    figs.tight_layout()
    figs.savefig(out / f"case{name}_spectra.png", dpi=90)
    plt.close(fig)
    plt.close(figs)


def peak_amplitude(t, x, skip):
    x = np.asarray(x)[t >= skip]
    return 0.5 * (x.max() - x.min())


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--fmu", default="Drillstring.fmu")
    ap.add_argument("--horizon", type=float, default=20.0, help="simulated seconds (200 = the paper's)")
    ap.add_argument("--interval", type=float, default=2e-3, help="output interval (s)")
    ap.add_argument("--cases", nargs="*", default=list(CASES))
    ap.add_argument("--study", type=float, default=8.0, help="horizon of the time-step study (0: skip)")
    ap.add_argument("--out", default="out/cases")
    ap.add_argument("--bit-law", choices=["formation", "detournay", "prescribed"], default="formation",
                    help="the bit law (docs/drilling.md; prescribed: the paper's formula as a force)")
    ap.add_argument("--matrix", action="store_true",
                    help="the study of docs/paper_cases.md (options x cases x realizations)")
    ap.add_argument("--workers", type=int, default=1, help="--matrix: runs in parallel")
    ap.add_argument("--matrix-horizon", type=float, default=None,
                    help="--matrix: horizon of the options and the further realizations (s; "
                         "default: --horizon)")
    ap.add_argument("--realization-horizon", type=float, default=None,
                    help="--matrix: horizon of the further realizations (s; default: --matrix-horizon)")
    ap.add_argument("--best", default=None,
                    help="--matrix: the option that reproduces most of the paper's findings: run its "
                         "further realizations and put it beside the default in the summary")
    ap.add_argument("--only", nargs="*", default=None,
                    help="--matrix: run only these run keys (CASE_OPTION_rK), then report on all found")
    args = ap.parse_args()
    if args.matrix:
        import paper_study
        if args.matrix_horizon is None:
            args.matrix_horizon = args.horizon
        if args.realization_horizon is None:
            args.realization_horizon = args.matrix_horizon
        paper_study.main(args)
        return
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    resources = pathlib.Path(__file__).resolve().parents[1] / "resources"
    configs = {}
    for name, (config, _) in CASES.items():
        configs[name] = str(resources / (config or "default_scenario.json"))
    skip = min(2.0, 0.1 * args.horizon)
    results = {}
    for name in args.cases:
        what = CASES[name][1]
        config = configs[name]
        print(f"Case {name} ({what}, bit law {args.bit_law}), {args.horizon} s")
        t0 = time.time()
        r, prof = simulate(args.fmu, config, args.horizon, args.interval, out, f"case{name}",
                           args.bit_law)
        results[name] = (r, prof, time.time() - t0)
        plot_case(name, r, out, skip)

    # Maxima along the string.
    fig, ax = plt.subplots(1, 3, figsize=(15, 6), sharey=True)
    for name, (r, prof, _) in results.items():
        for a, col, scale, label in zip(ax, ["max_contact_force", "max_friction_force", "max_penetration"],
                                        [1e-3, 1e-3, 1e3], ["contact force (kN)", "friction force (kN)", "penetration (mm)"]):
            a.plot(np.maximum(prof[col], 0) * scale, prof["md"], label=f"Case {name}", lw=0.8)
            a.set_xlabel(label)
    ax[0].set_ylabel("measured depth (m)")
    ax[0].invert_yaxis()
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend()
    fig.suptitle("Largest contact force, friction force and penetration over the run, along the string")
    fig.tight_layout()
    fig.savefig(out / "maxima_vs_depth.png", dpi=100)
    plt.close(fig)

    # Drilled trajectory.
    fig = plt.figure(figsize=(15, 5))
    a3 = fig.add_subplot(1, 4, 1, projection="3d")
    axes = [fig.add_subplot(1, 4, k) for k in (2, 3, 4)]
    for name, (r, _, _) in results.items():
        n, e, z = (r["bit_north"] - r["bit_north"][0]) * 1e3, (r["bit_east"] - r["bit_east"][0]) * 1e3, (r["bit_tvd"] - r["bit_tvd"][0]) * 1e3
        a3.plot(n, e, z, label=f"Case {name}", lw=0.7)
        for a, x, lab in zip(axes, [n, e, z], ["north", "east", "TVD"]):
            a.plot(r["time"], x, lw=0.7, label=f"Case {name}")
            a.set_title(f"bit {lab} − start (mm)")
            a.set_xlabel("time (s)")
    a3.set_xlabel("north (mm)")
    a3.set_ylabel("east (mm)")
    a3.set_zlabel("TVD (mm)")
    a3.invert_zaxis()
    for a in axes:
        a.grid(True, alpha=0.3)
        a.legend()
    fig.tight_layout()
    fig.savefig(out / "trajectory.png", dpi=100)
    plt.close(fig)

    # Time-step study (paper §5.1) on Case I.
    study = {}
    if args.study > 0:
        for dt in [5e-4, 1e-4, 5e-5]:
            label = f"study_{dt * 1e3:g}ms"
            print(f"time-step study: internal step {dt * 1e3:g} ms, {args.study} s")
            r, _ = simulate(args.fmu, configs["I"], args.study, 1e-3, out, label, args.bit_law, step=dt)
            study[dt] = r
        fig, ax = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
        for dt, r in study.items():
            ax[0].plot(r["time"], r["sensor2_lateral_velocity_n1"] * 1e3, lw=0.7, label=f"{dt * 1e3:g} ms")
            ax[1].plot(r["time"], r["sensor2_lateral_velocity_n2"] * 1e3, lw=0.7, label=f"{dt * 1e3:g} ms")
        ax[0].set_ylabel("lateral N1 at 4627 m (mm/s)")
        ax[1].set_ylabel("lateral N2 at 4627 m (mm/s)")
        ax[1].set_xlabel("time (s)")
        for a in ax:
            a.legend()
            a.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(out / "time_step_study.png", dpi=100)
        plt.close(fig)

    write_report(out, results, study, args, skip)


def write_report(out, results, study, args, skip):
    sc = json.loads((pathlib.Path(__file__).resolve().parents[1] / "resources" / "default_scenario.json").read_text())
    lines = [
        "# The paper's well: Cases I–III",
        "",
        f"Run by `python/run_cases.py --horizon {args.horizon:g} --bit-law {args.bit_law}` through "
        f"Drillstring.fmu in fmpy (outputs every {args.interval * 1e3:g} ms; amplitudes after the "
        f"first {skip:g} s).",
        "",
        "## Assumptions (the paper does not give these)",
        "",
        f"- {sc['description']}",
        "- Cases II and III: the bottom 150 m (6120–6270 m) elliptical, 453.0 × 337.36 mm, major axis at 0° and "
        "90° from the path frame's first normal (north). The paper does not say how its orientations are measured.",
        "- Start: the equilibrium of steady drilling (rotation, feed, gravity, the revolution-averaged bit load, "
        "wall contact with friction), the bit on bottom at 6270 m. No tuning of any constant.",
        "",
        "## Ours beside the paper's",
        "",
        "| quantity | Case I | Case II | Case III |",
        "|---|---|---|---|",
    ]

    def row(label, fn, paper=None):
        cells = []
        for name in ["I", "II", "III"]:
            if name in results:
                v = fn(*results[name][:2])
                cells.append(f"{v:.3g}" + (f" (paper {paper[name]:g})" if paper else ""))
            else:
                cells.append("–")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")

    row("bit peak axial-velocity amplitude (mm/s)",
        lambda r, p: 1e3 * peak_amplitude(r["time"], r["bit_axial_velocity"], skip), PAPER_BIT_AXIAL_MM_S)
    row("largest contact force below 5900 m (kN)", lambda r, p: 1e-3 * np.max(p["max_contact_force"][p["md"] > 5900]))
    row("largest contact force above 5900 m (kN)", lambda r, p: 1e-3 * np.max(p["max_contact_force"][p["md"] <= 5900]))
    row("largest penetration below 5900 m (mm)", lambda r, p: 1e3 * np.max(p["max_penetration"][p["md"] > 5900]))
    row("bit advance (mm)", lambda r, p: 1e3 * (r["bit_depth"][-1] - r["bit_depth"][0]))
    row("bit lateral excursion from its start (mm)",
        lambda r, p: 1e3 * np.max(np.hypot(r["bit_north"] - r["bit_north"][0], r["bit_east"] - r["bit_east"][0])))
    row("mean bit speed (rpm)", lambda r, p: RPM * np.mean(r["bit_angular_velocity"]))
    row("mean surface torque (kN·m)", lambda r, p: 1e-3 * np.mean(r["surface_torque"]))
    for name, (_, _, wall) in results.items():
        lines.append(f"\nCase {name}: {wall:.0f} s wall for {args.horizon:g} s simulated.")
    if study:
        lines += ["", "## Time-step study (paper §5.1): lateral velocity at 4627 m, Case I", "",
                  "| internal step | max lateral speed at 4627 m (mm/s) | max difference to 0.05 ms (mm/s) |", "|---|---|---|"]
        ref = study[5e-5]
        for dt, r in study.items():
            n = min(len(r), len(ref))
            speed = np.hypot(r["sensor2_lateral_velocity_n1"], r["sensor2_lateral_velocity_n2"])[:n]
            rspeed = np.hypot(ref["sensor2_lateral_velocity_n1"], ref["sensor2_lateral_velocity_n2"])[:n]
            diff = np.max(np.abs(r["sensor2_lateral_velocity_n1"][:n] - ref["sensor2_lateral_velocity_n1"][:n]))
            lines.append(f"| {dt * 1e3:g} ms | {1e3 * speed.max():.3g} | {1e3 * diff:.3g} |")
        lines.append("\nPlot: `time_step_study.png`.")
    lines += ["", "## Figures", "",
              "- `caseN_velocities.png`, `caseN_spectra.png`: axial, lateral (N1, N2) and angular velocity histories "
              "and amplitude spectra at 2726, 4627, 6017, 6175 m and at the bit",
              "- `maxima_vs_depth.png`: contact force, friction force and penetration maxima along the string",
              "- `trajectory.png`: the drilled trajectory in 3D and per axis", ""]
    (out / "report_numbers.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()

"""The paper's Cases I-III through Drillstring.fmu (`drillstring cases`): velocity histories and
spectra at the paper's depths and at the bit, contact/friction/penetration maxima along the
string, the drilled trajectory, a time-step study, and a markdown report beside the paper's
numbers. The runs go through the study engine (cached in OUT/runs).
"""

import pathlib

import matplotlib.pyplot as plt
import numpy as np

from . import cases, study, tables
from .signal import RPM, half_peak_to_peak, spectrum

STUDY_STEPS = [5e-4, 1e-4, 5e-5]  # s: the internal steps of the time-step study (paper §5.1)


def case_runs(args, outputs):
    """The cases' runs and the time-step study's, each with the paper's sensors and a profile."""
    runs = []
    for name in args.cases:
        values = {
            "config_file": str(cases.scenario_path(name)),
            "bit_law": args.bit_law,
            **cases.sensor_starts(),
            **args.start,
        }
        runs.append(
            study.Run(
                f"case{name}_{args.bit_law}",
                values,
                args.horizon,
                args.interval,
                outputs,
                profile=True,
            )
        )
    if args.study > 0:
        for dt in STUDY_STEPS:
            values = {
                "config_file": str(cases.scenario_path("I")),
                "bit_law": args.bit_law,
                "internal_step": dt,
                **cases.sensor_starts(),
                **args.start,
            }
            runs.append(
                study.Run(
                    f"study_{dt * 1e3:g}ms_{args.bit_law}",
                    values,
                    args.study,
                    1e-3,
                    outputs,
                    profile=True,
                )
            )
    return runs


def profile(out, run):
    return np.genfromtxt(out / "runs" / f"{run.key}_profile.csv", delimiter=",", names=True)


def plot_case(name, r, out, skip):
    t = r["time"]
    keep = t >= skip
    locs = cases.sensor_signals(r)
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


def main(args, model):
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    runs = case_runs(args, tuple(model.outputs()))
    done = study.run_all(args.fmu, runs, out / "runs", args.scheduler, args.workers)
    failed = [r.key for r in runs if done[r.key]["error"]]
    for key in failed:
        print(f"{key} failed: {done[key]['error']}")
    skip = min(2.0, 0.1 * args.horizon)
    results = {}
    for name, run in zip(args.cases, runs):
        if done[run.key]["error"]:
            continue
        r = done[run.key]
        arrays = {k: v for k, v in r.items() if isinstance(v, np.ndarray)}
        window = tables.window_of(model, run.values)
        tables.save_run(model, out / f"case{name}", arrays, window, args.format)
        results[name] = (r, profile(out, run), r["wall"])
        plot_case(name, r, out, skip)

    # Maxima along the string.
    fig, ax = plt.subplots(1, 3, figsize=(15, 6), sharey=True)
    for name, (r, prof, _) in results.items():
        for a, col, scale, label in zip(
            ax,
            ["max_contact_force", "max_friction_force", "max_penetration"],
            [1e-3, 1e-3, 1e3],
            ["contact force (kN)", "friction force (kN)", "penetration (mm)"],
        ):
            a.plot(np.maximum(prof[col], 0) * scale, prof["md"], label=f"Case {name}", lw=0.8)
            a.set_xlabel(label)
    ax[0].set_ylabel("measured depth (m)")
    ax[0].invert_yaxis()
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend()
    fig.suptitle(
        "Largest contact force, friction force and penetration over the run, along the string"
    )
    fig.tight_layout()
    fig.savefig(out / "maxima_vs_depth.png", dpi=100)
    plt.close(fig)

    # Drilled trajectory.
    fig = plt.figure(figsize=(15, 5))
    a3 = fig.add_subplot(1, 4, 1, projection="3d")
    axes = [fig.add_subplot(1, 4, k) for k in (2, 3, 4)]
    for name, (r, _, _) in results.items():
        n, e, z = (
            (r["bit_north"] - r["bit_north"][0]) * 1e3,
            (r["bit_east"] - r["bit_east"][0]) * 1e3,
            (r["bit_tvd"] - r["bit_tvd"][0]) * 1e3,
        )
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
    steps = {
        dt: done[r.key]
        for dt, r in zip(STUDY_STEPS, runs[len(args.cases) :])
        if not done[r.key]["error"]
    }
    if len(steps) == len(STUDY_STEPS):
        fig, ax = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
        for dt, r in steps.items():
            ax[0].plot(
                r["time"], r["sensor2_lateral_velocity_n1"] * 1e3, lw=0.7, label=f"{dt * 1e3:g} ms"
            )
            ax[1].plot(
                r["time"], r["sensor2_lateral_velocity_n2"] * 1e3, lw=0.7, label=f"{dt * 1e3:g} ms"
            )
        ax[0].set_ylabel("lateral N1 at 4627 m (mm/s)")
        ax[1].set_ylabel("lateral N2 at 4627 m (mm/s)")
        ax[1].set_xlabel("time (s)")
        for a in ax:
            a.legend()
            a.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(out / "time_step_study.png", dpi=100)
        plt.close(fig)

    write_report(out, results, steps, args, skip)
    return 1 if failed else 0


def write_report(out, results, study, args, skip):
    sc = cases.scenario("I")
    lines = [
        "# The paper's well: Cases I–III",
        "",
        f"Run by `drillstring cases --horizon {args.horizon:g} --bit-law {args.bit_law}` through "
        f"Drillstring.fmu (outputs every {args.interval * 1e3:g} ms; amplitudes after the "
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

    row(
        "bit peak axial-velocity amplitude (mm/s)",
        lambda r, p: 1e3 * half_peak_to_peak(r["time"], r["bit_axial_velocity"], skip),
        cases.PAPER_BIT_AXIAL_MM_S,
    )
    row(
        "largest contact force below 5900 m (kN)",
        lambda r, p: 1e-3 * np.max(p["max_contact_force"][p["md"] > 5900]),
    )
    row(
        "largest contact force above 5900 m (kN)",
        lambda r, p: 1e-3 * np.max(p["max_contact_force"][p["md"] <= 5900]),
    )
    row(
        "largest penetration below 5900 m (mm)",
        lambda r, p: 1e3 * np.max(p["max_penetration"][p["md"] > 5900]),
    )
    row("bit advance (mm)", lambda r, p: 1e3 * (r["bit_depth"][-1] - r["bit_depth"][0]))
    row(
        "bit lateral excursion from its start (mm)",
        lambda r, p: (
            1e3
            * np.max(np.hypot(r["bit_north"] - r["bit_north"][0], r["bit_east"] - r["bit_east"][0]))
        ),
    )
    row("mean bit speed (rpm)", lambda r, p: RPM * np.mean(r["bit_angular_velocity"]))
    row("mean surface torque (kN·m)", lambda r, p: 1e-3 * np.mean(r["surface_torque"]))
    for name, (_, _, wall) in results.items():
        lines.append(f"\nCase {name}: {wall:.0f} s wall for {args.horizon:g} s simulated.")
    if study:
        lines += [
            "",
            "## Time-step study (paper §5.1): lateral velocity at 4627 m, Case I",
            "",
            "| internal step | max lateral speed at 4627 m (mm/s) | max difference to 0.05 ms (mm/s) |",
            "|---|---|---|",
        ]
        ref = study[5e-5]
        for dt, r in study.items():
            n = min(len(r), len(ref))
            speed = np.hypot(r["sensor2_lateral_velocity_n1"], r["sensor2_lateral_velocity_n2"])[:n]
            diff = np.max(
                np.abs(
                    r["sensor2_lateral_velocity_n1"][:n] - ref["sensor2_lateral_velocity_n1"][:n]
                )
            )
            lines.append(f"| {dt * 1e3:g} ms | {1e3 * speed.max():.3g} | {1e3 * diff:.3g} |")
        lines.append("\nPlot: `time_step_study.png`.")
    lines += [
        "",
        "## Figures",
        "",
        "- `caseN_velocities.png`, `caseN_spectra.png`: axial, lateral (N1, N2) and angular velocity histories "
        "and amplitude spectra at 2726, 4627, 6017, 6175 m and at the bit",
        "- `maxima_vs_depth.png`: contact force, friction force and penetration maxima along the string",
        "- `trajectory.png`: the drilled trajectory in 3D and per axis",
        "",
    ]
    (out / "report_numbers.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))

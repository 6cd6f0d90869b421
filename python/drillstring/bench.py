"""Drillstring.fmu's speed (`drillstring bench`; docs/numerics.md, "Benchmark"): a scenario (Case
II by default) over a horizon at the FMU's default parameters, at each communication step
given. For each it prints the start-up (instantiate to exitInitializationMode: reading the
scenario, the steady start's statics), the stepping in wall and CPU s per simulated s with every
Real output read after each doStep (the FMU plus the per-call cost of fmpy's ctypes wrappers),
and the whole fmpy.simulate_fmu run (start-up, stepping, fmpy's recording). CPU seconds are the
process's own, the figure to trust on a loaded machine.
"""

import pathlib
import time

import fmpy
from tqdm import tqdm

from . import tables


def stepped(model, start, horizon, dt):
    """(start-up s, stepping wall s, stepping CPU s) of one run driven call by call."""
    outputs = [n for n in model.outputs() if model.variables[n].type == "Real"]
    t0 = time.perf_counter()
    inst = model.instance("bench")
    inst.start(start)
    t1 = time.perf_counter()
    c1 = time.process_time()
    for i in tqdm(range(round(horizon / dt)), desc=f"{dt:g} s steps", unit="step", leave=False):
        inst.step(i * dt, dt)
        inst.get(*outputs)
    t2 = time.perf_counter()
    c2 = time.process_time()
    inst.free()
    return t1 - t0, t2 - t1, c2 - c1


def main(args, model):
    start = args.start
    rows = []
    print(f"{args.fmu}, start values {start or 'none'}, {args.horizon:g} s, FMU defaults otherwise")
    for dt in args.steps:
        setup, stepping, cpu = stepped(model, start, args.horizon, dt)
        t0 = time.perf_counter()
        fmpy.simulate_fmu(
            str(model.path), stop_time=args.horizon, output_interval=dt, start_values=start
        )
        total = time.perf_counter() - t0
        print(
            f"communication step {dt:g} s: start-up {setup:.2f} s; stepping "
            f"{stepping / args.horizon:.3f} wall s ({cpu / args.horizon:.3f} CPU s) per "
            f"simulated s, doStep + getReal of every Real output; fmpy.simulate_fmu "
            f"{total:.2f} s in all, {(total - setup) / args.horizon:.3f} wall s per "
            f"simulated s past the start-up"
        )
        rows.append([dt, setup, stepping / args.horizon, cpu / args.horizon, total])
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    names = ["step", "startup", "wall_per_s", "cpu_per_s", "simulate_fmu"]
    # wall and CPU seconds per simulated second: a pure number
    units = dict(zip(names, ["s", "s", "1", "1", "s"]))
    tables.write(out / "bench", dict(zip(names, zip(*rows))), units)
    return 0

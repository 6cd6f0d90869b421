"""Drillstring.fmu's speed through fmpy (docs/numerics.md, "Benchmark"): a scenario (Case II by
default) over a horizon at the FMU's default parameters, at each communication step given. For
each it prints the start-up (instantiate to exitInitializationMode: reading the scenario, the
steady start's statics), the stepping in wall and CPU s per simulated s with every Real output
read after each doStep (fmpy's FMU2Slave: the FMU plus the per-call cost of fmpy's ctypes
wrappers), and the whole fmpy.simulate_fmu run (start-up, stepping, fmpy's recording). CPU
seconds are the process's own, the figure to trust on a loaded machine.

.venv/bin/python python/fmu_bench.py --fmu Drillstring.fmu --horizon 10 --steps 0.001,0.01
"""

import argparse
import shutil
import time

import fmpy
from fmpy.fmi2 import FMU2Slave


def stepped(md, unzipdir, config, horizon, dt):
    """(start-up s, stepping wall s, stepping CPU s) of one run driven call by call."""
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.valueReference for v in md.modelVariables
               if v.causality == "output" and v.type == "Real"]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    t0 = time.perf_counter()
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    if config:
        slave.setString([vr["config_file"]], [config])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    t1 = time.perf_counter()
    c1 = time.process_time()
    n = round(horizon / dt)
    for i in range(n):
        slave.doStep(currentCommunicationPoint=i * dt, communicationStepSize=dt)
        slave.getReal(outputs)
    t2 = time.perf_counter()
    c2 = time.process_time()
    slave.terminate()
    slave.freeInstance()
    return t1 - t0, t2 - t1, c2 - c1


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default="Drillstring.fmu")
    ap.add_argument("--config", default="case2.json",
                    help="config_file start value ('' = the default scenario, Case I)")
    ap.add_argument("--horizon", type=float, default=10.0, help="simulated seconds")
    ap.add_argument("--steps", default="0.001,0.01", help="communication steps (s), comma-separated")
    args = ap.parse_args()
    md = fmpy.read_model_description(args.fmu)
    unzipdir = fmpy.extract(args.fmu)
    start = {"config_file": args.config} if args.config else {}
    print(f"{args.fmu}, config_file '{args.config}', {args.horizon:g} s, FMU defaults otherwise")
    try:
        for dt in (float(s) for s in args.steps.split(",")):
            setup, stepping, cpu = stepped(md, unzipdir, args.config, args.horizon, dt)
            t0 = time.perf_counter()
            fmpy.simulate_fmu(args.fmu, stop_time=args.horizon, output_interval=dt,
                              start_values=start)
            total = time.perf_counter() - t0
            print(f"communication step {dt:g} s: start-up {setup:.2f} s; stepping "
                  f"{stepping / args.horizon:.3f} wall s ({cpu / args.horizon:.3f} CPU s) per "
                  f"simulated s, doStep + getReal of every Real output; fmpy.simulate_fmu "
                  f"{total:.2f} s in all, {(total - setup) / args.horizon:.3f} wall s per "
                  f"simulated s past the start-up")
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


if __name__ == "__main__":
    main()

"""The study engine: FMU runs on Dask, each cached on disk as it finishes.

A Run is one FMU run from t = 0 (start values by name, a horizon, a communication step, the
outputs to record). run_all() sends the runs to a LocalCluster (one single-threaded worker per
core) or to the cluster at a scheduler's address, and writes each result to CACHE/KEY.npz the
moment it arrives, so an interrupted study keeps every run that finished, and a repeated one
runs only what is not cached yet.

Nothing travels by shared path: the FMU's bytes and those of every config_file the client can
read (with a relative survey_csv beside it) go to the workers inside a WorkerPlugin, which
extracts them into a temporary directory on each worker. Each worker thread keeps one FMU
instance and resets it between runs (fmi2Reset); an instance that failed is freed and replaced.
"""

import dataclasses
import hashlib
import json
import os
import pathlib
import shutil
import sys
import tempfile
import threading
import time
import zipfile

import fmpy
import numpy as np
from distributed import Client, LocalCluster, WorkerPlugin, as_completed, get_worker
from tqdm import tqdm

from . import fmu as fmu_helper


@dataclasses.dataclass
class Run:
    key: str  # the cache file's name
    values: dict  # start values by name (SI)
    horizon: float  # simulated seconds
    interval: float = 0.01  # communication step (s)
    record: tuple = ()  # outputs recorded at every communication point
    profile: bool = False  # keep the FMU's contact profile (profile_file) of the run


# --- on the worker --------------------------------------------------------------------------


def simulate(inst, run, profile_path=None):
    """One run on an instance: the recorded outputs, error ('' or why it failed: the exception
    and the FMU's last logged errors), wall and CPU seconds, the profile CSV's text."""
    wall, cpu = time.perf_counter(), time.thread_time()
    values = dict(run.values)
    if profile_path is not None:
        values["profile_file"] = str(profile_path)
    result = {"error": "", "profile": ""}
    inst.partial = None
    try:
        if inst.started:  # a worker's instance, reused: as fresh (the test checks it)
            inst.reset()
        inst.start(values)
        result.update(inst.record(list(run.record), run.horizon, run.interval))
        if profile_path is not None:
            inst.terminate()  # the FMU writes the profile at fmi2Terminate
            result["profile"] = pathlib.Path(profile_path).read_text()
    except Exception as e:
        why = [f"{type(e).__name__}: {e}"] + inst.errors()[-3:]
        result["error"] = " | ".join(w.replace("\n", " ") for w in why)
        result.update(inst.partial or {})
    result["wall"] = time.perf_counter() - wall
    result["cpu"] = time.thread_time() - cpu
    return result


class FMUPlugin(WorkerPlugin):
    """Carries the FMU and the config files to a worker; keeps one instance per worker thread."""

    def __init__(self, fmu_bytes, configs):
        self.fmu_bytes = fmu_bytes
        self.configs = configs

    def setup(self, worker=None):
        self.dir = pathlib.Path(tempfile.mkdtemp(prefix="drillstring-study-"))
        path = self.dir / "model.fmu"
        path.write_bytes(self.fmu_bytes)
        self.unzipdir = self.dir / "fmu"
        with zipfile.ZipFile(path) as z:
            z.extractall(self.unzipdir)
        self.md = fmpy.read_model_description(str(path))
        self.paths = {}
        for i, (name, files) in enumerate(self.configs.items()):
            for rel, data in files.items():
                p = self.dir / f"config{i}" / rel
                p.parent.mkdir(parents=True, exist_ok=True)
                p.write_bytes(data)
            self.paths[name] = str(self.dir / f"config{i}" / "scenario.json")
        self.instances = {}
        self.lock = threading.Lock()

    def run(self, run):
        config = run.values.get("config_file")
        if config in self.paths:
            run = dataclasses.replace(run, values=dict(run.values, config_file=self.paths[config]))
        key = threading.get_ident()
        with self.lock:
            inst = self.instances.get(key)
        if inst is None:
            inst = fmu_helper.Instance(self.md, self.unzipdir, name="study")
            with self.lock:
                self.instances[key] = inst
        profile = self.dir / f"profile-{key}.csv" if run.profile else None
        result = simulate(inst, run, profile)
        if result["error"]:  # a failed instance is not trusted again
            with self.lock:
                self.instances.pop(key, None)
            inst.close()
        return result

    def teardown(self, worker=None):
        for inst in self.instances.values():
            inst.close()
        self.instances.clear()
        shutil.rmtree(self.dir, ignore_errors=True)


def _task(plugin_name, run):
    return get_worker().plugins[plugin_name].run(run)


# --- on the client --------------------------------------------------------------------------


def read_configs(values):
    """The config files named by the runs, as {name: {relative path: bytes}} (the scenario as
    scenario.json, its survey_csv beside it); names the client cannot read are left for the
    workers (the FMU's own resources)."""
    out = {}
    for v in values:
        p = pathlib.Path(v)
        if not v or not p.is_file():
            continue
        text = p.read_bytes()
        files = {"scenario.json": text}
        try:
            csv_name = json.loads(text).get("survey_csv")
        except (ValueError, AttributeError):
            csv_name = None
        if csv_name and not os.path.isabs(csv_name) and (p.parent / csv_name).is_file():
            files[csv_name] = (p.parent / csv_name).read_bytes()
        out[v] = files
    return out


def signature(run, fmu_digest, configs):
    """What a cached result must have been run with: the FMU, the values (a config file by its
    bytes), the step, the outputs and the profile; the horizon is compared separately (a longer
    run serves a shorter one)."""
    values = {
        k: (
            hashlib.sha256(repr(sorted(configs[v].items())).encode()).hexdigest()
            if k == "config_file" and v in configs
            else v
        )
        for k, v in sorted(run.values.items())
    }
    text = json.dumps(
        [fmu_digest, values, run.interval, list(run.record), run.profile], default=str
    )
    return hashlib.sha256(text.encode()).hexdigest()


def save(cache, run, result, sig):
    meta = {
        "signature": sig,
        "horizon": run.horizon,
        "interval": run.interval,
        "values": run.values,
        "error": result["error"],
        "wall": result["wall"],
        "cpu": result["cpu"],
    }
    arrays = {k: v for k, v in result.items() if isinstance(v, np.ndarray)}
    path = cache / f"{run.key}.npz"
    part = cache / f"{run.key}.part.npz"  # written whole, then renamed: never half a file
    np.savez_compressed(part, meta=np.array(json.dumps(meta, default=str)), **arrays)
    os.replace(part, path)
    if result.get("profile"):
        (cache / f"{run.key}_profile.csv").write_text(result["profile"])


def load(cache, key):
    """A cached result: the recorded arrays and its meta (error, wall, cpu, horizon, ...), or
    None."""
    path = pathlib.Path(cache) / f"{key}.npz"
    if not path.exists():
        return None
    with np.load(path) as f:
        if "meta" not in f.files:  # written before the engine: run again
            return None
        result = json.loads(str(f["meta"]))
        result.update({k: f[k] for k in f.files if k != "meta"})
    return result


def cached(cache, run, sig):
    r = load(cache, run.key)
    if r is None or r["error"] or r["signature"] != sig or r["horizon"] < run.horizon:
        return None
    return r


def run_all(fmu, runs, cache, scheduler=None, workers=None, progress=True, done=None):
    """Runs what is not cached of `runs` on Dask; returns {key: result}. done(run, result) is
    called for each run as its result is there (cached ones first)."""
    cache = pathlib.Path(cache)
    cache.mkdir(parents=True, exist_ok=True)
    fmu_bytes = pathlib.Path(fmu).read_bytes()
    configs = read_configs({r.values["config_file"] for r in runs if "config_file" in r.values})
    digest = hashlib.sha256(fmu_bytes).hexdigest()
    sigs = {r.key: signature(r, digest, configs) for r in runs}
    results, todo = {}, []
    for r in runs:
        hit = cached(cache, r, sigs[r.key])
        if hit is None:
            todo.append(r)
        else:
            results[r.key] = hit
            if done:
                done(r, hit)
    if todo:
        results.update(
            _compute(
                todo,
                fmu_bytes,
                configs,
                digest,
                cache,
                sigs,
                scheduler,
                workers,
                progress,
                done,
                len(runs),
            )
        )
    return results


def package_zip(directory):
    """This package's modules in directory/drillstring.zip, importable from the zip."""
    path = directory / "drillstring.zip"
    here = pathlib.Path(__file__).resolve().parent
    with zipfile.ZipFile(path, "w") as z:
        for module in sorted(here.glob("*.py")):
            z.write(module, f"drillstring/{module.name}")
    return path


def _compute(
    todo, fmu_bytes, configs, digest, cache, sigs, scheduler, workers, progress, done, total
):
    name = f"drillstring-study-{digest[:16]}"
    if scheduler:
        cluster, client = None, Client(scheduler)
    else:
        os.environ.setdefault("OMP_NUM_THREADS", "1")
        cluster = LocalCluster(
            n_workers=workers or os.cpu_count(),
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=":0",
        )
        client = Client(cluster)
    results = {}
    bar = tqdm(
        total=total, initial=total - len(todo), unit="run", disable=not progress, file=sys.stderr
    )
    try:
        if scheduler:
            # The workers need not have this repository: the package goes to them as a zip
            # (Dask gives it to workers that join later too).
            with tempfile.TemporaryDirectory() as tmp:
                client.upload_file(str(package_zip(pathlib.Path(tmp))))
        client.register_plugin(FMUPlugin(fmu_bytes, configs), name=name)
        futures = {client.submit(_task, name, r, pure=False): r for r in todo}
        for fut in as_completed(futures):
            r = futures[fut]
            try:
                result = fut.result()
            except Exception as e:  # the worker died or the task could not run
                result = {
                    "error": f"{type(e).__name__}: {e}".replace("\n", " "),
                    "wall": 0.0,
                    "cpu": 0.0,
                }
            save(cache, r, result, sigs[r.key])
            results[r.key] = result
            if done:
                done(r, result)
            bar.update(1)
    finally:
        # A cluster keeps a registered plugin and gives it to every worker that joins.
        try:
            client.unregister_worker_plugin(name)
        except Exception:  # never registered, or the scheduler is gone
            pass
        bar.close()
        client.close()
        if cluster is not None:
            cluster.close()
    return results

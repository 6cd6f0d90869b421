"""Many instances: 100 cycles in one process, two instances in two threads at once, and a
leak check of instantiate/step/free under valgrind."""

import pathlib
import shutil
import subprocess
import threading

import pytest

from conftest import SHORT, Slave, run_steps

HERE = pathlib.Path(__file__).resolve().parent


def one_run(md, unzipped, name="run", steps=10):
    s = Slave(md, unzipped, name=name)
    s.start()
    rows = run_steps(s, steps, 0.005)
    s.free()
    return rows


def test_hundred_cycles_in_one_process(md, unzipped):
    reference = one_run(md, unzipped)
    for k in range(100):
        assert one_run(md, unzipped, name=f"cycle{k}") == reference, f"cycle {k}"


def test_two_instances_in_two_threads(md, unzipped):
    reference = one_run(md, unzipped, steps=60)
    results = {}

    def work(key):
        results[key] = one_run(md, unzipped, name=key, steps=60)

    threads = [threading.Thread(target=work, args=(k,)) for k in ("left", "right")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results["left"] == reference
    assert results["right"] == reference


@pytest.mark.skipif(
    shutil.which("valgrind") is None or shutil.which("gcc") is None, reason="needs valgrind and gcc"
)
def test_no_leak_under_valgrind(md, unzipped, tmp_path):
    host = tmp_path / "host"
    subprocess.run(["gcc", "-O1", "-o", str(host), str(HERE / "host.c"), "-ldl"], check=True)
    so = pathlib.Path(unzipped) / "binaries" / "linux64" / "Drillstring.so"
    uri = (pathlib.Path(unzipped) / "resources").as_uri()
    r = subprocess.run(
        [
            "valgrind",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
            "--error-exitcode=9",
            str(host),
            str(so),
            uri,
            str(SHORT),
            md.guid,
        ],
        capture_output=True,
        text=True,
        timeout=900,
    )
    log = r.stdout + r.stderr
    assert r.returncode == 0, log[-4000:]
    assert "cycle 2 hook load" in log
    assert "definitely lost: 0 bytes" in log or "no leaks are possible" in log, log[-3000:]
    assert "indirectly lost: 0 bytes" in log or "no leaks are possible" in log, log[-3000:]

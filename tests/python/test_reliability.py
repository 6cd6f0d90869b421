"""Reliability: serialized states that cannot lie, and an FMU that holds up under soak and
concurrency.

- Every kind of damaged state stream is refused by fmi2DeSerializeFMUstate with fmi2Error and a
  message naming what did not match, and the instance stays usable.
- 1000 instantiate -> initialize -> step -> free cycles with resident memory flat.
- A long run in one instance (40 s simulated here; `drillstring soak` for the hour) with
  memory flat and no NaN.
- 8 instances in 8 threads, each bit-identical to a serial run.
- fmi2Reset after a Discard and after an Error, then a run bit-identical to a fresh instance.
"""

import json
import math
import struct
import threading
import time
import zlib

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2LastSuccessfulTime

from conftest import OUTPUTS, SHORT, Slave, run_steps
from drillstring import soak
from drillstring.signal import rad_s

DISCARD, ERROR = 2, 3
OTHER_GUID = "{00000000-0000-0000-0000-000000000000}"
FORMAT_VERSION = (
    6  # fmi2/src/state_format.rs VERSION: the motor and the autodriller modes made it 6
)
# Resident memory may grow by first-touched heap pages; the C heap in use must not.
RSS_LIMIT_KB = 1024
HEAP_LIMIT_KB = 128


def header_len(guid):
    return 8 + 4 + 4 + len(guid) + 8 + 4


# --- serialized states ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def saved(md, unzipped):
    """A state of the short string after 20 steps, serialized, and the 30 steps that follow it."""
    a = Slave(md, unzipped, name="source")
    a.start()
    run_steps(a, 20, 0.005)
    blob = a.save()
    after = run_steps(a, 30, 0.005, t0=0.1)
    a.free()
    print(f"\nserialized state of the 750 m string: {len(blob)} bytes")
    return blob, after


@pytest.fixture
def target(md, unzipped):
    """A running instance to deserialize into."""
    s = Slave(md, unzipped, name="target")
    s.start()
    run_steps(s, 3, 0.005)
    yield s
    s.fmu.freeInstance()


def refuse(slave, data, *words):
    """fmi2DeSerializeFMUstate refuses `data` with fmi2Error and a logged message with `words`;
    the instance's outputs are unchanged."""
    before = slave.get(*OUTPUTS)
    slave.messages.clear()
    with pytest.raises(FMICallException) as e:
        slave.fmu.deSerializeFMUstate(bytes(data))
    assert f"status {ERROR}" in str(e.value), e.value
    errors = [m for s, _, m in slave.messages if s == ERROR]
    assert len(errors) == 1, slave.messages
    for w in words:
        assert w in errors[0], f"{w!r} not in {errors[0]!r}"
    assert slave.get(*OUTPUTS) == before
    return errors[0]


def still_usable(slave, blob, after):
    """The instance takes the good state and continues exactly as the original did."""
    slave.restore(blob)
    assert run_steps(slave, 30, 0.005, t0=0.1) == after


def test_header_names_format_guid_length_and_crc(saved, md):
    blob, _ = saved
    head = header_len(md.guid)
    assert blob[:8] == b"DSFMUST\0"
    assert struct.unpack_from("<II", blob, 8) == (FORMAT_VERSION, len(md.guid))
    assert blob[16 : 16 + len(md.guid)].decode() == md.guid
    length, crc = struct.unpack_from("<QI", blob, head - 12)
    payload = blob[head:]
    assert length == len(payload)
    # The FMU's CRC-32 is zlib's (CRC-32/IEEE), computed independently here.
    assert crc == zlib.crc32(payload)
    assert json.loads(payload)["model"]["run"]["hht"]["t"] == pytest.approx(0.1, abs=1e-12)


def test_truncated_and_doubled_streams_are_refused(saved, target, md):
    blob, after = saved
    head = header_len(md.guid)
    for n in [0, 4, 7]:
        refuse(target, blob[:n], "not a serialized Drillstring state")
    for n in [
        8,
        11,
        12,
        15,
        16,
        40,
        head - 12,
        head - 1,
        head,
        head + 1,
        len(blob) // 2,
        len(blob) - 1,
    ]:
        refuse(target, blob[:n], "size mismatch")
    msg = refuse(
        target, blob + blob, "size mismatch", f"declares a payload of {len(blob) - head} bytes"
    )
    assert f"{2 * len(blob) - head} bytes follow" in msg
    still_usable(target, blob, after)


def test_every_tenth_of_the_stream_changed_is_refused(saved, target, md):
    """A byte flipped, a byte changed by one and a digit changed into another, in each tenth of
    the stream; and in each field of the header."""
    blob, after = saved
    head = header_len(md.guid)
    for k in range(10):
        at = max(head, k * len(blob) // 10)
        for change in (lambda b: b ^ 0xFF, lambda b: (b + 1) % 256):
            bad = bytearray(blob)
            bad[at] = change(bad[at])
            refuse(target, bad, "checksum mismatch")
        # The first decimal digit from there on, into another digit (a 3 into a 7, ...).
        digit = next(i for i in range(at, len(blob)) if chr(blob[i]).isdigit())
        bad = bytearray(blob)
        bad[digit] = ord(str((int(chr(blob[digit])) + 4) % 10))
        refuse(target, bad, "checksum mismatch", "CRC-32")
    # A digit of the time in the JSON text: the stream still parses, as version 2 accepted.
    at = blob.index(b'"time":') + len(b'"time":')
    bad = bytearray(blob)
    bad[at] = ord("7") if bad[at] != ord("7") else ord("3")
    json.loads(bad[head:])
    refuse(target, bad, "checksum mismatch")
    # Each header field.
    for at, words in [
        (0, ["not a serialized"]),
        (3, ["not a serialized"]),
        (8, ["format version mismatch"]),
        (12, ["GUID mismatch"]),
        (20, ["GUID mismatch"]),
        (head - 12, ["size mismatch"]),
        (head - 5, ["size mismatch"]),
        (head - 4, ["checksum mismatch"]),
        (head - 1, ["checksum mismatch"]),
        (len(blob) - 1, ["checksum mismatch"]),
    ]:
        bad = bytearray(blob)
        bad[at] ^= 0x01
        refuse(target, bad, *words)
    still_usable(target, blob, after)


def test_other_fmu_and_older_format_are_refused(saved, target, md):
    blob, after = saved
    head = header_len(md.guid)
    other = bytearray(blob)
    other[16 : 16 + len(md.guid)] = OTHER_GUID.encode()
    refuse(target, other, "GUID mismatch", OTHER_GUID, md.guid)
    # A version 2 stream: magic, version 2, the JSON.
    v2 = b"DSFMUST\0" + struct.pack("<I", 2) + blob[head:]
    refuse(target, v2, "format version mismatch", "version 2", f"reads version {FORMAT_VERSION}")
    # A well-formed envelope (right length and CRC) around something that is not a state.
    payload = b'{"phase":"Instantiated"}'
    forged = blob[: head - 12] + struct.pack("<QI", len(payload), zlib.crc32(payload)) + payload
    refuse(target, forged, "does not parse as a state")
    refuse(target, b"NOTSTATE" + blob[8:], "not a serialized Drillstring state")
    still_usable(target, blob, after)


# --- soak ---------------------------------------------------------------------------------------


def memory_growth(samples):
    """(VmRSS growth, C heap growth or None) in kB from the first sample to the largest."""
    rss0, heap0 = samples[0][1], samples[0][2]
    rss = max(s[1] for s in samples) - rss0
    heap = None if heap0 is None else max(s[2] for s in samples) - heap0
    return rss, heap


def test_thousand_cycles_with_memory_flat(md, unzipped, capsys):
    """1000 instantiate -> initialize (steady equilibrium) -> one 1 ms step -> terminate -> free
    cycles on one loaded library, memory sampled every 100 cycles after a warm-up of 100."""
    r = soak.cycles(md, unzipped, 1000, warmup=100, sample=100, steps=1, step=0.001)
    rss, heap = memory_growth(r["rss"])
    with capsys.disabled():
        print(
            f"\n1000 cycles in {r['wall']:.1f} s; after the warm-up VmRSS +{rss} kB, C heap +{heap} kB"
        )
    assert len(r["rows"]) == 1, "every cycle gives the same outputs"
    assert all(math.isfinite(x) for x in next(iter(r["rows"])))
    assert len(r["rss"]) == 10
    assert rss < RSS_LIMIT_KB, r["rss"]
    assert heap is None or heap < HEAP_LIMIT_KB, r["rss"]


def test_long_run_with_memory_flat_and_no_nan(md, unzipped, capsys):
    """40 s simulated at 10 ms steps, the top drive switched between 90 and 120 rpm every 10 s
    (the string stick-slips); memory sampled every 5 s after the first 10 s. (The hour:
    drillstring soak.)"""
    r = soak.long_run(
        md,
        unzipped,
        40.0,
        step=0.01,
        period=10.0,
        warmup=10.0,
        sample=5.0,
        speeds=(rad_s(90.0), rad_s(120.0)),
    )
    rss, heap = memory_growth(r["rss"])
    with capsys.disabled():
        print(
            f"\n40 s simulated in {r['wall']:.1f} s; after 10 s VmRSS +{rss} kB, C heap +{heap} kB"
        )
    assert r["steps"] == 4000
    assert r["nonfinite"] == 0
    assert len(r["rss"]) == 7
    assert rss < RSS_LIMIT_KB, r["rss"]
    assert heap is None or heap < HEAP_LIMIT_KB, r["rss"]
    # It drilled: the hole is more than 0.05 m deeper.
    assert r["last"]["hole_depth"] - r["first"]["hole_depth"] > 0.05, (r["first"], r["last"])


def one_run(md, unzipped, name, speed, ready=None, span=None):
    s = Slave(md, unzipped, name=name)
    if ready is not None:
        ready.wait(timeout=60)
    t0 = time.monotonic()
    s.start(inputs={"top_drive_speed": speed})
    rows = run_steps(s, 60, 0.01)
    if span is not None:
        span[name] = (t0, time.monotonic())
    s.free()
    return rows


def test_eight_instances_in_eight_threads(md, unzipped):
    """Eight instances with different top-drive speeds, in eight threads at once (more threads
    than CI's 2 cores), each bit-identical to the same run done serially."""
    speeds = [2 * math.pi * (0.6 + 0.1 * i) for i in range(8)]
    serial = [one_run(md, unzipped, f"serial{i}", v) for i, v in enumerate(speeds)]
    assert len({json.dumps(r) for r in serial}) == 8, "the runs differ, so a mix-up would show"
    ready = threading.Barrier(8)
    results, errors, span = {}, [], {}

    def work(i):
        try:
            results[i] = one_run(md, unzipped, f"thread{i}", speeds[i], ready, span)
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append((i, repr(e)))

    threads = [threading.Thread(target=work, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    assert not errors, errors
    assert max(a for a, _ in span.values()) < min(b for _, b in span.values()), (
        "the runs overlapped"
    )
    for i in range(8):
        assert results[i] == serial[i], f"thread {i} differs from its serial run"


# --- fmi2Reset ---------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def fresh(md, unzipped):
    """40 steps of a fresh instance, and its serialized state at the end."""
    s = Slave(md, unzipped, name="fresh")
    s.start()
    rows = run_steps(s, 40, 0.005)
    blob = s.fmu.serializeFMUstate(s.fmu.getFMUstate())
    s.free()
    return rows, blob


def run_after_reset(slave):
    slave.fmu.reset()
    slave.start()
    rows = run_steps(slave, 40, 0.005)
    return rows, slave.fmu.serializeFMUstate(slave.fmu.getFMUstate())


def test_reset_after_discard_runs_as_fresh(md, unzipped, fresh, tmp_path):
    """A Newton tolerance no step can meet: fmi2DoStep discards; after fmi2Reset the instance
    runs the short string exactly as a fresh one (scenario, parameter and input back to their
    start values)."""
    sc = json.loads(SHORT.read_text())
    sc["solver"] = {"tolerance": 1e-300}
    tight = tmp_path / "tight.json"
    tight.write_text(json.dumps(sc))
    s = Slave(md, unzipped, name="discard", logging=True)
    s.fmu.setReal([s.vr["friction_coefficient"]], [0.3])
    s.start(scenario=tight, inputs={"top_drive_speed": 8.0})
    with pytest.raises(FMICallException) as e:
        s.fmu.doStep(0.0, 0.005)
    assert f"status {DISCARD}" in str(e.value), e.value
    assert any(st == DISCARD and "failed" in m for st, _, m in s.messages), s.messages
    assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == 0.0  # the state at 0 s is kept
    assert run_after_reset(s) == fresh
    s.free()


def test_reset_after_error_runs_as_fresh(md, unzipped, fresh):
    """A communication point that does not match the FMU's time, and a NaN input: fmi2Error;
    after fmi2Reset the instance runs exactly as a fresh one (parameter and input back to their
    start values)."""
    s = Slave(md, unzipped, name="error")
    s.fmu.setReal([s.vr["friction_coefficient"]], [0.3])
    s.start()
    run_steps(s, 5, 0.005)
    s.fmu.setReal([s.vr["top_drive_speed"]], [8.0])
    run_steps(s, 5, 0.005, t0=0.025)
    with pytest.raises(FMICallException) as e:
        s.fmu.doStep(0.5, 0.005)  # the FMU is at 0.05 s
    assert f"status {ERROR}" in str(e.value)
    with pytest.raises(FMICallException):
        s.fmu.setReal([s.vr["top_drive_speed"]], [float("nan")])
    assert any(st == ERROR and "does not match the FMU time" in m for st, _, m in s.messages), (
        s.messages
    )
    assert run_after_reset(s) == fresh
    s.free()

"""Same text, options and seed give the same ``scene.json`` bytes on an idle machine, on a machine whose CPUs
are saturated by other processes, and under a clock that races ahead: every search budget is counted in nodes
or iterations, never in seconds."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest

import hsm

TEXT = "A bedroom with a bed, a nightstand with a lamp on it, and a desk with a chair in front of it."
SEED = 2


def _scene_json() -> bytes:
    return hsm.generate(TEXT, seed=SEED).to_json().encode("utf-8")


@pytest.fixture(scope="module")
def idle() -> bytes:
    return _scene_json()


def test_same_bytes_with_the_cpu_saturated(idle):
    n = max(2, min(4, (os.cpu_count() or 2) + 1))
    busy = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(n)]
    try:
        time.sleep(0.2)
        assert all(p.poll() is None for p in busy)  # the load is really there while we generate
        loaded = _scene_json()
        assert all(p.poll() is None for p in busy)
    finally:
        for p in busy:
            p.kill()
        for p in busy:
            p.wait(timeout=10)
    assert loaded == idle


def test_same_bytes_when_every_clock_reading_jumps_ten_minutes(idle, monkeypatch):
    """A machine a million times slower, as far as any clock can tell: nothing may depend on it."""
    ticks = iter(range(1, 10**12))
    for name in ("perf_counter", "monotonic", "time", "process_time"):
        monkeypatch.setattr(time, name, lambda: 600.0 * next(ticks))
    assert _scene_json() == idle

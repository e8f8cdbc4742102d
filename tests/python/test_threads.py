"""Long calls release the GIL: other Python threads run meanwhile, and two threads process two
captures at the same time."""
import threading
import time

import pytest

import papilio


@pytest.fixture(scope="module")
def long_capture():
    """A 200 s synthetic capture (100,000 frames): processing it on one core takes about 0.7 s."""
    capture, _ = papilio.synth(seed=11, duration_s=200)
    return capture


def test_python_runs_while_papilio_processes(long_capture):
    """With the GIL held for the call, the main thread would stall for the call's whole length."""
    done = threading.Event()
    worker = threading.Thread(target=lambda: (papilio.process(long_capture, threads=1), done.set()))
    ticks = []
    start = time.perf_counter()
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    call_s = time.perf_counter() - start
    longest_stall_s = max(b - a for a, b in zip([start] + ticks, ticks + [time.perf_counter()]))
    assert call_s > 0.2, f"the call took only {call_s:.3f} s: too short to tell"
    assert longest_stall_s < 0.25 * call_s, f"main thread stalled {longest_stall_s:.3f} s of {call_s:.3f} s"


def test_two_threads_process_two_captures_at_once(long_capture):
    """Both calls are in flight together: with the GIL held, the second could start only when the
    first returned (intervals disjoint). Issue 16's throughput target (two threads >= 1.6x one on
    two cores) is measured by bench/python_read.py: it needs both cores free, which a shared
    machine does not promise a test."""
    spans = {}

    def run(name, capture):
        start = time.perf_counter()
        papilio.process(capture, threads=1)
        spans[name] = (start, time.perf_counter())

    threads = [threading.Thread(target=run, args=(name, c)) for name, c in (("a", long_capture),
                                                                             ("b", long_capture.copy()))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (a0, a1), (b0, b1) = spans["a"], spans["b"]
    overlap = min(a1, b1) - max(a0, b0)
    shorter = min(a1 - a0, b1 - b0)
    assert overlap > 0.5 * shorter, f"calls overlapped {overlap:.3f} s of {shorter:.3f} s"

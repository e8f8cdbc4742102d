"""Long calls release the GIL: other Python threads run meanwhile, and two threads processing two
captures take about the time of one."""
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


def best_of(runs, work):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return min(times)


def test_two_threads_process_two_captures_in_parallel(long_capture):
    """Issue 16's target is 1.6x on two cores (bench/python_read.py reports the ratio); the test
    asserts 1.2x, which a held GIL (1.0x) cannot reach. ctest runs it alone (RUN_SERIAL); another
    tenant's load can still take the margin (measured 1.27x beside a -j2 build)."""
    captures = [long_capture, long_capture.copy()]

    def serial():
        for c in captures:
            papilio.process(c, threads=1)

    def parallel():
        threads = [threading.Thread(target=papilio.process, args=(c,), kwargs={"threads": 1}) for c in captures]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    one, two = best_of(3, serial), best_of(3, parallel)
    assert one / two >= 1.2, f"one thread {one:.3f} s, two threads {two:.3f} s: {one / two:.2f}x"

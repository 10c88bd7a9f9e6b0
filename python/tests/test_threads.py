# SPDX-License-Identifier: Apache-2.0
"""The GIL is released while the library works, and calls from several threads are safe and
deterministic."""

import os
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

import ddcodec


@pytest.fixture(scope="module")
def cloth():
    return ddcodec.procedural("cloth", frames=60, resolution=96)  # 9409 vertices, ~0.5 s


def _encode(animation):
    return ddcodec.encode(animation, threads=1)[0]


def _loop_rate(seconds):
    """Iterations per second of the loop below when it has the interpreter to itself."""
    ticks, end = 0, time.monotonic() + seconds
    while time.monotonic() < end:
        ticks += 1
    return ticks / seconds


def test_python_runs_while_an_encode_runs(cloth):
    alone = _loop_rate(0.1)
    done = threading.Event()
    worker = threading.Thread(target=lambda: (_encode(cloth), done.set()))
    ticks = 0
    start = time.monotonic()
    worker.start()
    while not done.is_set():
        time.monotonic()
        ticks += 1  # an encode holding the GIL would stop this loop until it returns
    worker.join()
    seconds = time.monotonic() - start
    assert seconds > 0.05, "the encode is too short to tell"
    # Released, the loop keeps much of its speed (measured here: a third on a loaded
    # machine, more on an idle one); held, it would run only during the milliseconds of
    # Python around the encode (measured: 0.02).
    assert ticks > 0.1 * alone * seconds, (ticks, alone, seconds)


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs two cores")
def test_two_encodes_at_once_take_less_time_than_in_turn(cloth):
    expected = _encode(cloth)
    timings = []
    # Up to three tries: another process on the machine can take a core for a while, but a
    # held GIL fails every try.
    for _ in range(3):
        start = time.monotonic()
        serial = [_encode(cloth), _encode(cloth)]
        serial_seconds = time.monotonic() - start
        with ThreadPoolExecutor(2) as pool:
            start = time.monotonic()
            parallel = list(pool.map(_encode, [cloth, cloth]))
            parallel_seconds = time.monotonic() - start
        assert serial == [expected, expected] and parallel == [expected, expected]
        timings.append((parallel_seconds, serial_seconds))
        # Ideal is 0.5 on two idle cores; the GIL held throughout would give 1.0.
        if parallel_seconds < 0.8 * serial_seconds:
            return
    pytest.fail(f"two threads were not faster than one: (parallel, serial) seconds {timings}")


def test_bytes_do_not_depend_on_threads(cloth):
    one = ddcodec.encode(cloth, threads=1)[0]
    assert ddcodec.encode(cloth, threads=2)[0] == one
    assert ddcodec.encode(cloth, threads=0)[0] == one


def test_decoders_share_nothing_across_threads(cloth):
    data = _encode(cloth)
    expected = ddcodec.decode(data).positions
    decoder = ddcodec.FrameDecoder(data)
    with ThreadPoolExecutor(2) as pool:
        frames = list(pool.map(decoder.frame, range(60)))
        wholes = list(pool.map(lambda _: ddcodec.decode(data).positions, range(4)))
    for f, frame in enumerate(frames):
        assert (frame == expected[f]).all()
    for whole in wholes:
        assert (whole == expected).all()

"""Long work releases the GIL, reports progress, and Ctrl-C (or an exception from the
progress callback) cancels it within a second."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import cycleshade as cs


def test_a_second_python_thread_runs_while_a_render_does():
    # The second thread notes the time, again and again; were the GIL held through the
    # render, its notes would stop for the whole render.
    notes, stop = [], threading.Event()

    def note():
        while not stop.is_set():
            notes.append(time.monotonic())
            time.sleep(0.001)

    thread = threading.Thread(target=note)
    thread.start()
    try:
        start = time.monotonic()
        cs.render(scene="torus", size=(400, 300), spp=64, backend="cpu")
        end = time.monotonic()
    finally:
        stop.set()
        thread.join()
    during = [t for t in notes if start <= t <= end]
    gaps = np.diff([start, *during, end])
    assert len(during) > 10
    assert gaps.max() < 0.5 * (end - start), f"the second thread stood still {gaps.max():.2f} s of {end - start:.2f} s"


def test_progress_is_reported_on_the_calling_thread():
    seen = []
    cs.render(scene="torus", size=(200, 150), spp=4, backend="cpu",
              progress=lambda what, f: seen.append((what, f, threading.get_ident())))
    assert len(seen) >= 2
    assert all(what == "rendering" and ident == threading.get_ident() for what, _, ident in seen)
    assert [f for _, f, _ in seen] == sorted(f for _, f, _ in seen)
    assert seen[-1][1] == 1.0


class Stop(Exception):
    pass


def test_an_exception_from_the_progress_callback_cancels_at_once():
    # The render would take a minute; the callback's own exception ends it at the first report.
    def stop(what, fraction):
        stop.at = time.monotonic()
        raise Stop()

    with pytest.raises(Stop):
        cs.render(scene="torus", size=(1600, 1200), spp=64, backend="cpu", progress=stop)
    assert time.monotonic() - stop.at < 1.0


def ctrl_c_after(seconds):
    """Sends SIGINT to this process after `seconds`; returns a function that says when."""
    pressed = {}

    def press():
        time.sleep(seconds)
        pressed["at"] = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=press).start()
    return lambda: pressed["at"]


def test_ctrl_c_cancels_a_render_within_a_second():
    # A render of a minute or more.
    pressed_at = ctrl_c_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        cs.render(scene="torus", size=(1600, 1200), spp=64, backend="cpu")
    assert time.monotonic() - pressed_at() < 1.0


def test_ctrl_c_cancels_a_trace_within_a_second():
    # Half a million streamlines take half a minute; SIGINT after 0.5 s, once tracing runs
    # (setting up the lines of a few million seeds takes a second of its own, not cancelled).
    pressed_at = ctrl_c_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        cs.streamlines("abc", random=500_000)
    assert time.monotonic() - pressed_at() < 1.0

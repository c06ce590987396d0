"""Progress shown while things run: the time left from the recent rate as h:mm:ss
(cfddem.progressbar), one status line rewritten on a terminal and spaced elsewhere
(cfddem.statusline), and the solver's log followed to the terminal (cfddem.progress) from a
synthetic log: only what the run writes after the offset, a line still being written left
for the next look, the last state shown when the run ends (SIGTERM to the real command)."""
from __future__ import annotations

import io
import signal
import subprocess
import sys
import time

import pytest

from cfddem import progress
from cfddem.progressbar import ProgressBar, hms, track
from cfddem.statusline import StatusLine


class Clock:
    def __init__(self):
        self.t = 1000.0

    def __call__(self) -> float:
        return self.t


class Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


@pytest.mark.parametrize("seconds,text", [
    (0, "0:00:00"), (59.4, "0:00:59"), (59.6, "0:01:00"), (3599, "0:59:59"),
    (3600, "1:00:00"), (36 * 3600 + 61, "36:01:01"), (None, "-:--:--"), (-1, "-:--:--"),
    (float("inf"), "-:--:--"), (float("nan"), "-:--:--")])
def test_hms(seconds, text):
    assert hms(seconds) == text


def test_eta_from_the_recent_rate_not_the_whole_run():
    """500 items at 1 s, then 50 at 4 s (the bed has filled): 450 left at 4 s each is
    0:30:00; the whole-run average (700 s / 550) would say 0:09:33."""
    clock, out = Clock(), io.StringIO()
    bar = ProgressBar(1000, "test", stream=out, clock=clock)
    assert bar.seconds_left() is None and "ETA -:--:--" in bar.text()
    for _ in range(500):
        clock.t += 1
        bar.update()
    assert bar.seconds_left() == pytest.approx(500.0)
    for _ in range(50):
        clock.t += 4
        bar.update()
    assert bar.seconds_left() == pytest.approx(1800.0)
    text = bar.text()
    assert "550/1000" in text and " 55 %" in text and "ETA 0:30:00" in text
    assert "elapsed 0:11:40" in text
    bar.to(1000)
    assert bar.seconds_left() == 0 and "ETA 0:00:00" in bar.text()


def test_window_is_5_percent_of_the_run_at_least_30_s():
    """After 10 000 s at 1 item/s the rate halves: 100 s later the window (5 % = 505 s) still
    holds 405 s of the fast rate, so the ETA is between the two rates' answers."""
    clock = Clock()
    bar = ProgressBar(100_000, "test", stream=io.StringIO(), clock=clock)
    for _ in range(10_000):
        clock.t += 1
        bar.update()
    for _ in range(50):
        clock.t += 2
        bar.update()
    n_left = 100_000 - 10_050
    rate = (405 + 50) / 505                       # items per second over the window
    assert bar.seconds_left() == pytest.approx(n_left / rate, rel=0.01)


def test_status_line_not_a_terminal_spaced_last_state_always():
    clock, out = Clock(), io.StringIO()
    line = StatusLine(out, every=10, clock=clock)
    for k in range(25):                            # one state a second for 25 s
        line.show(f"state {k}")
        clock.t += 1
    line.close()
    assert out.getvalue().splitlines() == ["state 0", "state 10", "state 20", "state 24"]


def test_status_line_on_a_terminal_rewritten_in_place():
    out = Tty()
    line = StatusLine(out)
    line.show("a longer state")
    line.show("short")
    line.close("final")
    text = out.getvalue()
    assert text.count("\n") == 1 and text.endswith("\n")
    assert text.split("\r")[1:] == ["a longer state", "short" + " " * 9, "final" + " " * 0 + "\n"]


def test_track_counts_every_item():
    out = io.StringIO()
    assert list(track(range(7), "items", stream=out)) == list(range(7))
    assert out.getvalue().splitlines()[-1].startswith("items [")
    assert "7/7 100 %" in out.getvalue().splitlines()[-1]


LOG = """\
Progress: t = 0.1 s, 10 % done, particles 50, elapsed 0:00:10, ETA 0:01:30
End
"""  # a previous run's, before the offset

RUN = """\
Time = 0.2
Progress: t = 0.2 s, 20 % done, particles 120, elapsed 0:00:05, ETA 0:01:00
Time = 0.4
Progress: t = 0.4 s, 40 % done, particles 300, elapsed 0:00:12, ETA 0:01:40
Time = 0.41
Progress: t = 0.41 s, 41 % done, parti"""      # being written


def test_parse_a_progress_line():
    p = progress.parse("Progress: t = 0.0123 s, 12 % done, particles 300, "
                       "elapsed 1:02:03, ETA 10:00:59")
    assert p == {"t": "0.0123", "percent": "12", "particles": "300", "elapsed": "1:02:03",
                 "eta": "10:00:59"}
    assert progress.parse("Time = 0.0123") is None
    assert progress.parse("Progress: t = 1 s, 5 % done, particles 3, elapsed 0:00:01, "
                          "ETA -:--:--")["eta"] == "-:--:--"


def test_follow_a_synthetic_log_from_its_offset(tmp_path):
    log = tmp_path / "log.vansDemFoam"
    log.write_text(LOG + RUN)
    out = io.StringIO()
    p = progress.follow(log, len(LOG), StatusLine(out, every=0), running=lambda: False)
    assert p["t"] == "0.4" and p["eta"] == "0:01:40"
    lines = out.getvalue().splitlines()
    assert lines[0] == f"vansDemFoam: starting | log {log.resolve()}"
    assert lines[-1] == ("vansDemFoam: t = 0.4 s, 40 % done, particles 300, elapsed 0:00:12, "
                         f"ETA 0:01:40 | log {log.resolve()}")
    assert not any("0.1 s" in ln or "0.41 s" in ln for ln in lines)


def test_follow_a_log_not_written_yet(tmp_path):
    out = io.StringIO()
    assert progress.follow(tmp_path / "log.vansDemFoam.restart", 0, StatusLine(out, every=0),
                           running=lambda: False) is None
    assert out.getvalue().startswith("vansDemFoam: starting | log ")


def test_the_command_follows_a_growing_log_and_ends_on_sigterm(tmp_path):
    log = tmp_path / "log.vansDemFoam"
    log.write_text(LOG)
    cmd = [sys.executable, "-m", "cfddem.progress", str(log), "--offset", str(len(LOG)),
           "--every", "0", "--poll", "0.05"]
    proc = subprocess.Popen(cmd, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    try:
        with open(log, "a") as f:
            for line in RUN.splitlines(keepends=True):
                f.write(line)
                f.flush()
                time.sleep(0.05)
        time.sleep(0.3)
        assert proc.poll() is None, "it ended before the run did"
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0 and out == ""
    lines = err.splitlines()
    assert lines[0].startswith("vansDemFoam: starting")
    assert lines[-1].startswith("vansDemFoam: t = 0.4 s, 40 % done, particles 300, "
                                "elapsed 0:00:12, ETA 0:01:40 | log ")

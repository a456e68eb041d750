"""`sumodrive collect` on a real tiny collection: real SUMO, the real expert, real rendered frames."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from sumodrive.harness.core.dataformat import CAMERAS, FRAME_COLUMNS, decode_depth_cm, encode_depth_cm
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import Control
from sumodrive.harness.data.collect import (
    DEFAULT_IMAGE_SIZE_PX,
    CollectConfig,
    NoiseInjector,
    Perturbation,
    collect,
    split_frames,
)
from tests.harness.procs import kill_group, left_behind, process_group

# 144 frames = 72 per weather, episodes capped at 24 frames -> 3 episodes per weather
CONFIG = dict(town="town01", density="regular", weathers=("ClearNoon", "WetNoon"), hours=0.004, seed=3,
              noise_injection=0.5, image_size_px=32, max_episode_s=2.4, progress=False)  # fmt: skip
CLI_ARGS = ["collect", "--town", "town01", "--density", "regular", "--weathers", "ClearNoon,WetNoon", "--hours",
            "0.004", "--seed", "3", "--noise-injection", "0.5", "--image-size", "32", "--max-episode-s", "2.4",
            "--no-progress"]  # fmt: skip
N_EPISODES = 6


def _config(out: Path, **kw) -> CollectConfig:
    return CollectConfig(out=out, **{**CONFIG, **kw})


def _files(data: Path) -> dict[str, bytes]:
    """Every file of every episode (relative path -> bytes), episode.json without the code version."""
    out = {}
    for p in sorted((data / "episodes").rglob("*")):
        if p.is_file():
            b = p.read_bytes()
            if p.name == "episode.json":
                meta = json.loads(b)
                meta.pop("git_commit")
                b = json.dumps(meta, sort_keys=True).encode()
            out[str(p.relative_to(data))] = b
    return out


@pytest.fixture(scope="module")
def data(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("collect") / "DATA"
    collect(_config(out))
    return out


def _rows(folder: Path) -> list[dict]:
    with open(folder / "frames.csv", newline="") as fh:
        return list(csv.DictReader(fh))


def test_default_image_size_is_the_cpu_presets():
    from sumodrive.model.presets import CPU

    assert CPU.image_size == (DEFAULT_IMAGE_SIZE_PX, DEFAULT_IMAGE_SIZE_PX)


def test_manifest_totals(data):
    m = json.loads((data / "manifest.json").read_text())
    eps = sorted(p for p in (data / "episodes").iterdir())
    assert len(eps) == m["episodes"] == N_EPISODES
    frames = sum(len(_rows(p)) for p in eps)
    assert m["frames"] == frames == 144
    assert m["hours"] == frames / 10 / 3600
    assert {w: v["frames"] for w, v in m["by_weather"].items()} == {"ClearNoon": 72, "WetNoon": 72}
    assert m["by_town"]["town01"]["hours"] == m["by_density"]["regular"]["hours"] == m["hours"]
    assert m["seeds"] == [3] and m["appearance_version"] >= 1 and m["image_size_px"] == 32
    assert all("0.1" in v or "unknown" in v for v in m["code_versions"])


def test_every_frame_has_its_files_and_row(data):
    for ep in sorted((data / "episodes").iterdir()):
        rows = _rows(ep)
        meta = json.loads((ep / "episode.json").read_text())
        assert list(rows[0]) == list(FRAME_COLUMNS)
        assert [int(r["frame"]) for r in rows] == list(range(meta["frames"]))
        names = {p.name for p in ep.iterdir()}
        want = {f"{m}_{c}_{f:05d}.png" for m in ("rgb", "seg", "depth") for c in CAMERAS for f in range(len(rows))}
        assert names == want | {"frames.csv", "episode.json"}
        assert {r["weather"] for r in rows} == {meta["weather"]} and {r["episode"] for r in rows} == {
            str(meta["index"])
        }
        import cv2

        assert cv2.imread(str(ep / "rgb_left_00000.png")).shape == (32, 32, 3)
        assert cv2.imread(str(ep / "depth_central_00000.png"), cv2.IMREAD_UNCHANGED).dtype == np.uint16
        seg = cv2.imread(str(ep / "seg_central_00000.png"), cv2.IMREAD_UNCHANGED)
        assert seg.dtype == np.uint8 and seg.ndim == 2 and 7 in seg  # the road is in view


def test_labels_are_the_clean_control_and_noise_is_flagged(data):
    rows = [r for ep in sorted((data / "episodes").iterdir()) for r in _rows(ep)]
    noisy = [r for r in rows if r["noise"] == "1"]
    clean = [r for r in rows if r["noise"] == "0"]
    assert noisy and clean
    for r in rows:
        t, b, a = float(r["throttle"]), float(r["brake"]), float(r["acceleration"])
        assert a == (t if t > 0 else -b)
        assert -1 <= float(r["steer"]) <= 1 and 1 <= int(r["command"]) <= 4
    for r in clean:
        assert (r["exec_steer"], r["exec_throttle"], r["exec_brake"]) == (r["steer"], r["throttle"], r["brake"])
    assert any(r["exec_steer"] != r["steer"] for r in noisy)
    # the expert drives off: speed grows within the first second of the first episode
    first = _rows(data / "episodes" / "town01_ClearNoon_regular_s3_e0")
    assert float(first[10]["speed_mps"]) > 0.5


def test_interrupted_collection_resumes_to_identical_data(data, tmp_path):
    out = tmp_path / "DATA"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[3])}
    proc = subprocess.Popen([sys.executable, "-m", "sumodrive", *CLI_ARGS, "--out", str(out)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)  # fmt: skip
    deadline = time.monotonic() + 120
    complete = []
    while time.monotonic() < deadline and proc.poll() is None:
        complete = [p for p in (out / "episodes").glob("town01_*") if (p / "episode.json").is_file()]
        if complete:
            break
        time.sleep(0.02)
    assert proc.poll() is None, proc.stderr.read().decode()
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    done_at_kill = [p.name for p in (out / "episodes").glob("town01_*")]
    assert 1 <= len(done_at_kill) < N_EPISODES
    collect(_config(out))
    assert not list((out / "episodes").glob(".tmp-*"))
    assert _files(out) == _files(data)  # same seed, same bytes: nothing duplicated, nothing missing
    m = json.loads((out / "manifest.json").read_text())
    assert m["frames"] == 144 and m["episodes"] == N_EPISODES


def test_rerun_skips_and_other_settings_are_refused(data):
    before = {p: p.stat().st_mtime_ns for p in (data / "episodes").rglob("*.csv")}
    m = collect(_config(data))
    assert m["frames"] == 144
    assert {p: p.stat().st_mtime_ns for p in (data / "episodes").rglob("*.csv")} == before
    with pytest.raises(SumodriveError, match="other settings"):
        collect(_config(data, hours=0.008))
    with pytest.raises(SumodriveError, match="--image-size 32"):
        collect(_config(data, image_size_px=40, weathers=("ClearSunset",)))


def test_other_seed_differs_and_other_conditions_append(data, tmp_path):
    out = tmp_path / "DATA"
    collect(_config(out, seed=4, weathers=("ClearNoon",), hours=0.001))
    a = (data / "episodes" / "town01_ClearNoon_regular_s3_e0" / "frames.csv").read_bytes()
    b = (out / "episodes" / "town01_ClearNoon_regular_s4_e0" / "frames.csv").read_bytes()
    assert a != b
    collect(_config(out, seed=4, weathers=("WetNoon",), hours=0.001, density="empty"))
    m = json.loads((out / "manifest.json").read_text())
    assert {w: (v["episodes"], v["frames"]) for w, v in m["by_weather"].items()} == {
        "ClearNoon": (2, 36),
        "WetNoon": (2, 36),
    }
    assert set(m["by_density"]) == {"regular", "empty"} and m["hours"] == 72 / 10 / 3600


def test_workers_give_the_same_data(data, tmp_path):
    out = tmp_path / "DATA"
    collect(_config(out, workers=2))
    assert _files(out) == _files(data)


def test_bad_options_are_one_line_errors(tmp_path):
    cases = (
        (["--hours", "0"], "--hours"),
        (["--weathers", "Fog"], "valid weathers"),
        (["--noise-injection", "2"], "--noise-injection"),
        (["--density", "x"], "valid densities"),
    )
    for args, words in cases:
        r = subprocess.run([sys.executable, "-m", "sumodrive", "collect", "--hours", "0.01",
                            "--out", str(tmp_path / "x"), *args], capture_output=True, text=True)  # fmt: skip
        err = r.stderr.strip().splitlines()
        assert r.returncode == 2 and len(err) == 1 and words in err[0], r.stderr


def test_split_frames_and_noise_injector():
    for total, cap in ((72, 24), (73, 24), (5, 24), (2400, 2400), (2401, 2400)):
        parts = split_frames(total, cap)
        assert sum(parts) == total and max(parts) <= cap and max(parts) - min(parts) <= 1
        assert len(parts) == -(-total // cap)
    clean = Control(0.1, 0.5, 0.0)
    never = NoiseInjector(0.0, np.random.default_rng(0))
    assert all(never.apply(s, clean) == (clean, False) for s in range(100))
    always = NoiseInjector(1.0, np.random.default_rng(0))
    executed, flag = always.apply(0, clean)
    assert flag and always.current is not None and 5 <= always.current.n_steps <= 20
    p = Perturbation(10, 10, 0.4, 0.0)
    heights = [p.shape(s) for s in range(8, 22)]
    assert heights[:2] == [0.0, 0.0] and heights[-2:] == [0.0, 0.0]
    assert max(heights) == pytest.approx(0.9) and heights[2:7] == sorted(heights[2:7])
    runs = []
    for _ in range(2):
        inj = NoiseInjector(0.3, np.random.default_rng(5))
        runs.append([inj.apply(s, clean) for s in range(200)])
    assert runs[0] == runs[1] and 0 < sum(f for _c, f in runs[0]) < 200


def test_depth_encoding_round_trip():
    d = np.array([[0.0, 0.004, 1.234, 19.995], [655.34, 700.0, 1000.0, np.inf]], np.float32)
    e = encode_depth_cm(d)
    assert e.dtype == np.uint16 and e.tolist() == [[0, 0, 123, 2000], [65534, 65535, 65535, 65535]]
    back = decode_depth_cm(e)
    assert np.abs(back[0] - d[0]).max() <= 0.005 and back[1, 1:].tolist() == [1000.0] * 3


def test_config_replace_keeps_validation(tmp_path):
    from sumodrive.harness.data.collect import validate_config

    with pytest.raises(SumodriveError, match="repeats"):
        validate_config(replace(_config(tmp_path), weathers=("ClearNoon", "ClearNoon")))


def test_stall_rule():
    from sumodrive.harness.data.collect import stalled as _stalled

    h: list[float] = []
    assert not any(_stalled(h, 0.04 * i, 100) for i in range(100))  # 4 m in the first 100 steps: too early
    assert _stalled(h, 4.0, 100)  # 4 m over the last 100 steps
    h = []
    assert not any(_stalled(h, 0.06 * i, 100) for i in range(300))  # 6 m per 100 steps


def test_other_appearance_version_is_refused(data, tmp_path):
    import shutil

    out = tmp_path / "DATA"
    shutil.copytree(data, out)
    meta_path = out / "episodes" / "town01_WetNoon_regular_s3_e0" / "episode.json"
    meta = json.loads(meta_path.read_text())
    meta_path.write_text(json.dumps({**meta, "appearance_version": meta["appearance_version"] - 1}))
    with pytest.raises(SumodriveError, match="appearance version"):
        collect(_config(out, weathers=("ClearSunset",), hours=0.001))
    assert not list((out / "episodes").glob("*ClearSunset*"))


def test_kill_9_of_a_two_worker_collection_leaves_no_process_and_resumes_identically(data, tmp_path):
    """SIGKILL of the main process of ``collect --workers 2``: its workers and multiprocessing's
    resource tracker go with it (they used to run on, orphaned), and the same command again gives
    the uninterrupted collection's files byte for byte."""
    out = tmp_path / "DATA"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[3])}
    proc = subprocess.Popen([sys.executable, "-m", "sumodrive", *CLI_ARGS, "--workers", "2", "--out", str(out)],
                            env=env, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)  # fmt: skip
    deadline = time.monotonic() + 120
    try:
        while not [p for p in (out / "episodes").glob("town01_*") if (p / "episode.json").is_file()]:
            assert proc.poll() is None, proc.stderr.read().decode()
            assert time.monotonic() < deadline
            time.sleep(0.02)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
        assert not left_behind(proc.pid), f"left behind: {process_group(proc.pid)}"
    finally:
        kill_group(proc.pid)
    collect(_config(out))
    assert _files(out) == _files(data)


def test_sigterm_of_a_two_worker_collection_stops_now_and_resumes_identically(data, tmp_path):
    """``kill`` (SIGTERM) of ``collect --workers 2``: exit 143 with one line and no traceback, its
    workers killed rather than left to finish the episodes they were recording (no episode is
    finished after the signal, but one that ends in the instant it lands), nothing left behind,
    and the same command again gives the uninterrupted collection's files byte for byte."""
    out = tmp_path / "DATA"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[3])}
    proc = subprocess.Popen([sys.executable, "-m", "sumodrive", *CLI_ARGS, "--workers", "2", "--out", str(out)],
                            env=env, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)  # fmt: skip

    def finished() -> int:
        return len([p for p in (out / "episodes").glob("town01_*") if (p / "episode.json").is_file()])

    deadline = time.monotonic() + 120
    try:
        while not finished():
            assert proc.poll() is None, proc.stderr.read()
            assert time.monotonic() < deadline
            time.sleep(0.02)
        at_signal = finished()
        os.kill(proc.pid, signal.SIGTERM)
        _out, err = proc.communicate(timeout=60)
        assert proc.returncode == 143, err
        assert err.count("\n") == 1 and "resumes" in err and "Traceback" not in err, err
        assert not left_behind(proc.pid), f"left behind: {process_group(proc.pid)}"
    finally:
        kill_group(proc.pid)
    assert finished() <= at_signal + 1, "the workers recorded their episodes to the end after the signal"
    collect(_config(out))
    assert _files(out) == _files(data)


def test_kill_9_of_a_collection_worker_is_one_line_and_resumes_identically(data, tmp_path):
    """A worker of ``collect --workers 2`` killed mid-episode: the collection stops with one error
    line (no traceback) saying the same command resumes, and it does, to the same files."""
    out = tmp_path / "DATA"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[3])}
    proc = subprocess.Popen([sys.executable, "-m", "sumodrive", *CLI_ARGS, "--workers", "2", "--out", str(out)],
                            env=env, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)  # fmt: skip
    deadline = time.monotonic() + 120

    def workers() -> list[int]:
        out = []
        for pid in process_group(proc.pid):
            try:
                if pid != proc.pid and b"resource_tracker" not in Path(f"/proc/{pid}/cmdline").read_bytes():
                    out.append(pid)
            except OSError:
                pass  # gone meanwhile
        return out

    try:
        while not workers():
            assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read()
            time.sleep(0.05)
        time.sleep(1.0)  # let it start an episode
        while True:  # a process seen a moment ago may have ended (a short-lived helper): kill a live worker
            assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read()
            try:
                os.kill(workers()[0], signal.SIGKILL)
                break
            except (ProcessLookupError, IndexError):
                time.sleep(0.05)
        _out, err = proc.communicate(timeout=120)
    finally:
        kill_group(proc.pid)
    assert proc.returncode == 2, err
    assert err.count("error:") == 1 and "worker died" in err and "Traceback" not in err, err
    collect(_config(out))
    assert _files(out) == _files(data)

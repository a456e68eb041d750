"""Replay: bit-identical re-runs, detection of a tampered log, FCD export, the replay video."""

from __future__ import annotations

import gzip
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from sumodrive.harness.cli import main
from sumodrive.harness.eval.criteria.geometry import box_corners
from sumodrive.harness.runs.results import EpisodeKey, read_episodes
from sumodrive.harness.runs.runner import RunConfig, evaluate
from sumodrive.harness.runs.video import BevLayer, draw_bev


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("run")
    report = evaluate(RunConfig(suite="quickstart", agent="expert", seeds=(0, 1), out=out, workers=0))
    assert len(report.ran) == 4 and not report.failed
    return out


def test_replay_check_passes_on_every_episode(run, capsys):
    for row in read_episodes(run).itertuples():
        key = f"{row.route_id}:{row.weather}:{row.seed}"
        assert main(["replay", str(run), "--episode", key, "--check"]) == 0, key
        out = capsys.readouterr().out
        assert f"recorded trajectory_sha256 {row.trajectory_sha256}" in out
        assert f"replayed trajectory_sha256 {row.trajectory_sha256}" in out and "check: identical" in out


def test_replay_check_fails_on_a_tampered_log(run, tmp_path, capsys):
    bad = tmp_path / "bad"
    shutil.copytree(run, bad)
    steps = bad / "steps" / "1_ClearNoon_0.csv.gz"
    with gzip.open(steps, "rt") as f:
        lines = f.read().splitlines()
    cells = lines[11].split(",")  # step 10
    cells[1] = repr(float(cells[1]) + 1e-9)  # x_m moved by a nanometre
    lines[11] = ",".join(cells)
    with gzip.open(steps, "wt") as f:
        f.write("\n".join(lines) + "\n")
    assert main(["replay", str(bad), "--episode", "1:ClearNoon:0", "--check"]) == 1
    out = capsys.readouterr().out
    assert "step log differs from the replay at step 10" in out
    # a tampered recorded hash is caught too, and both hashes are printed
    ep = (bad / "episodes.csv").read_text()
    sha = read_episodes(bad).trajectory_sha256[0]
    (bad / "episodes.csv").write_text(ep.replace(sha, "0" * 64))
    assert main(["replay", str(bad), "--episode", "0:ClearNoon:0", "--check"]) == 1
    out = capsys.readouterr().out
    assert f"recorded trajectory_sha256 {'0' * 64}" in out and f"replayed trajectory_sha256 {sha}" in out


def test_replay_unknown_episode_is_a_clear_error(run, capsys):
    assert main(["replay", str(run), "--episode", "7:ClearNoon:0"]) == 2
    assert "no episode 7:ClearNoon:0" in capsys.readouterr().err
    assert main(["replay", str(run), "--episode", "nonsense"]) == 2


def test_fcd_export(run, tmp_path):
    fcd = tmp_path / "ep.fcd.xml"
    assert main(["replay", str(run), "--episode", "1:ClearNoon:1", "--fcd", str(fcd), "--check"]) == 0
    root = ET.parse(fcd).getroot()
    assert root.tag == "fcd-export"
    steps = root.findall("timestep")
    n = int(read_episodes(run).query("route_id == 1 and seed == 1").steps.iloc[0])
    assert len(steps) == n
    assert [float(t.get("time")) for t in steps[:3]] == [0.0, 0.1, 0.2]
    for t in steps:
        ids = [v.get("id") for v in t.findall("vehicle")]
        assert ids[0] == "ego" and len(ids) > 1 and len(set(ids)) == len(ids)
    assert any(t.findall("person") for t in steps)  # regular traffic has pedestrians
    ego = steps[-1].find("vehicle")
    assert 0.0 <= float(ego.get("angle")) < 360.0 and float(ego.get("speed")) >= 0.0


def test_fcd_vehicles_are_what_sumos_own_fcd_output_writes(run, tmp_path, monkeypatch):
    # the same replay with SUMO writing its own --fcd-output: every vehicle record (the ego included)
    # is the same in x, y, speed and angle; the persons are the same people (their positions are the
    # harness's, kept on the walking areas, so they may differ)
    import libsumo

    ours, sumos = tmp_path / "ours.xml", tmp_path / "sumo.xml"
    start = libsumo.start
    monkeypatch.setattr(libsumo, "start", lambda args, *a, **k: start([*args, "--fcd-output", str(sumos)], *a, **k))
    assert main(["replay", str(run), "--episode", "1:ClearNoon:1", "--fcd", str(ours), "--check"]) == 0
    monkeypatch.undo()
    read = lambda path: {t.get("time"): {(c.tag, c.get("id")): c.attrib for c in t} for t in ET.parse(path).getroot()}  # noqa: E731
    o, s = read(ours), read(sumos)
    assert list(s)[: len(o)] == list(o) and len(s) == len(o) + 1  # SUMO also writes the state after the last step
    vehicles = people = 0
    for t, records in o.items():
        for (tag, vid), rec in records.items():
            assert (tag, vid) in s[t], (t, vid)
            theirs = s[t][tag, vid]
            if tag == "vehicle":
                vehicles += 1
                assert [rec[f] for f in ("x", "y", "speed")] == [theirs[f] for f in ("x", "y", "speed")], (t, vid)
                assert float(rec["angle"]) % 360 == float(theirs["angle"]) % 360, (t, vid)  # SUMO writes 360.00
            else:
                people += 1
        assert len(records) == len(s[t]), t
    assert vehicles > 1000 and people > 1000


def final_bar_lines(err: str) -> list[str]:
    """The last state of each tqdm bar written to stderr (bars redraw their line after a CR)."""
    return [line.rsplit("\r", 1)[-1] for line in err.split("\n") if line.strip()]


def test_replay_shows_its_steps_on_stderr_unless_no_progress(run, capsys):
    steps = int(read_episodes(run).query("route_id == 0 and seed == 0").steps.iloc[0])
    capsys.readouterr()
    assert main(["replay", str(run), "--episode", "0:ClearNoon:0", "--check"]) == 0
    out, err = capsys.readouterr()
    assert "check: identical" in out and "%|" not in out
    (bar,) = final_bar_lines(err)
    assert bar.startswith("replay 0:ClearNoon:0: 100%|") and f"| {steps}/{steps} [" in bar and "step/s" in bar, err
    assert main(["replay", str(run), "--episode", "0:ClearNoon:0", "--check", "--no-progress"]) == 0
    assert capsys.readouterr().err == ""


def test_replay_video(run, tmp_path, capsys):
    pytest.importorskip("sumodrive.render.renderer")
    video = tmp_path / "ep.mp4"
    capsys.readouterr()
    assert main(["replay", str(run), "--episode", "1:ClearNoon:0", "--video", str(video), "--fps", "1",
                 "--scale", "0.2"]) == 0  # fmt: skip
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(video))
    meta = next(reader)
    frames = list(reader)
    steps = int(read_episodes(run).query("route_id == 1 and seed == 0").steps.iloc[0])
    replayed, filmed = final_bar_lines(capsys.readouterr().err)  # the episode's steps, then the video's
    assert replayed.startswith("replay 1:ClearNoon:0: 100%|") and f"| {steps}/{steps} [" in replayed
    assert filmed.startswith("video: 100%|") and f"| {steps}/{steps} [" in filmed
    assert len(frames) == -(-steps // 10)  # one frame a second
    assert meta["size"] == (180, 60 + 180)  # three 60 px cameras above a 180 px bird's-eye view
    assert len(frames[0]) == 180 * 240 * 3


def test_bev_draws_actors_where_they_are():
    class Snap:
        vehicle_ids = np.array(["v0"])
        vehicle_xyz = np.array([[10.0, 0.0, 0.0]])
        vehicle_heading = np.array([0.0])
        vehicle_size = np.array([[4.0, 2.0, 1.5]])
        vehicle_color = np.array([[0, 0, 255]], np.uint8)  # pure blue (RGB)
        pedestrian_ids = np.array([])
        light_state = np.array(["r"])
        light_stop_line = np.array([[[-5.0, -10.0], [5.0, -10.0]]])

    class Ego:
        x_m, y_m, heading_rad = 0.0, 0.0, 0.0

    layer = BevLayer(np.zeros((400, 400, 3), np.uint8), 4.0, -50.0, 50.0)
    img = draw_bev(layer, Snap, Ego, np.zeros((0, 2)), 280)  # 70 m at 4 px/m, no resize
    centre = 140
    assert tuple(img[centre, centre + 40]) == (255, 0, 0)  # the vehicle 10 m east, BGR blue
    assert tuple(img[centre, centre - 40]) == (0, 0, 0)  # nothing 10 m west
    assert tuple(img[centre + 40, centre]) == (0, 0, 255)  # red stop line 10 m south
    assert img[centre, centre, 2] > 200  # the ego, red
    assert box_corners([0, 0, np.pi / 2, 4, 2])[0] == pytest.approx([-1.0, 2.0])


def test_episode_key_round_trip():
    assert EpisodeKey.parse("3:WetNoon:2") == EpisodeKey(3, "WetNoon", 2)
    assert str(EpisodeKey(3, "WetNoon", 2)) == "3:WetNoon:2" and EpisodeKey(3, "WetNoon", 2).tag == "3_WetNoon_2"

"""``sumodrive report``: a real page from real runs, opened in headless Chromium; its numbers are the
runs' own tables; bad folders and outputs give one-line errors and nothing written is lost."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pandas as pd
import pytest

from sumodrive.harness.cli import main
from sumodrive.harness.core.config import load_suite
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.maps.mapinfo import load_map, plan_route
from sumodrive.harness.runs.leaderboard import LB_KEY, leaderboard_results
from sumodrive.harness.runs.report import INFRACTION_CLASSES, fmt_pm, read_run, read_runs
from sumodrive.harness.runs.report_figures import CLASS_STYLE, FailedRoute, map_figure
from sumodrive.harness.runs.results import read_episodes, read_infractions
from sumodrive.harness.runs.runner import RunConfig, evaluate

ROOT = Path(__file__).resolve().parents[3]
STUDY = ROOT / "results" / "policy-study" / "nocrash-town02-busy-newweather"


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> tuple[Path, Path]:
    """Two real quickstart runs (town02, two routes): the expert on seed 0 (both complete) and
    the brake agent on seeds 0 and 1 (four timeouts)."""
    root = tmp_path_factory.mktemp("report-runs")
    evaluate(RunConfig(agent="expert", seeds=(0,), workers=0, out=root / "expert"))
    evaluate(RunConfig(agent="brake", seeds=(0, 1), workers=0, out=root / "brake"))
    return root / "expert", root / "brake"


def require_chromium() -> str:
    """Debian's chromium on PATH; otherwise the test is skipped with how to get it, except under CI
    (``CI`` set), where a missing browser fails: CI must run every test."""
    exe = shutil.which("chromium")
    if exe is None:
        why = "no chromium on PATH (Debian's package, not on the Python index): apt-get install -y chromium"
        if os.environ.get("CI"):
            pytest.fail(f"{why}; under CI every test runs (.ci/run installs it)")
        pytest.skip(why)
    return exe


@pytest.fixture
def browser() -> str:
    return require_chromium()


def chromium(page: Path, profile: Path, *flags: str) -> subprocess.CompletedProcess:
    """Debian's chromium, headless, on ``page`` (root needs --no-sandbox; its own profile folder)."""
    exe = require_chromium()
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", f"--user-data-dir={profile}",
           "--virtual-time-budget=10000", *flags, page.resolve().as_uri()]  # fmt: skip
    return subprocess.run(cmd, capture_output=True, text=True, timeout=60)


def loaded_figures(page: Path, profile: Path) -> tuple[int, int]:
    """(figures decoded, images on the page) as the page's own script counted them in Chromium."""
    dom = chromium(page, profile, "--dump-dom").stdout
    body = re.search(r"<body[^>]*>", dom)
    assert body, dom[:500]
    loaded = re.search(r'data-figures-loaded="(\d+)"', body.group(0))
    total = re.search(r'data-figures-total="(\d+)"', body.group(0))
    assert loaded and total, f"the page's script did not run: {body.group(0)}"
    return int(loaded.group(1)), int(total.group(1))


def test_report_of_two_real_runs_renders_in_chromium_with_every_figure(browser, runs, tmp_path):
    expert, brake = runs
    out = tmp_path / "report"
    r = subprocess.run([sys.executable, "-m", "sumodrive", "report", str(expert), str(brake), "--out", str(out),
                        "--no-progress"], capture_output=True, text=True, cwd=ROOT)  # fmt: skip
    assert r.returncode == 0, r.stderr
    page = out / "index.html"
    text = page.read_text()
    # self-contained: every image is inline, nothing is fetched
    assert text.count("<img ") == 4 == text.count('src="data:image/png;base64,')  # scores, per km, two maps
    assert not re.search(r'(src|href)="(https?:|//|file:)', text)
    assert json.loads((out / "report.json").read_text())["figures"] == ["scores", "infractions", "map expert",
                                                                        "map brake"]  # fmt: skip
    assert loaded_figures(page, tmp_path / "profile") == (4, 4)

    shot = tmp_path / "shot.png"
    chromium(page, tmp_path / "profile", "--window-size=1280,2400", f"--screenshot={shot}")
    img = cv2.imread(str(shot))
    assert img is not None and img.shape[:2] == (2400, 1280)
    not_white = (img < 235).any(axis=2).mean()
    colours = len(np.unique(img.reshape(-1, 3)[::7], axis=0))
    assert img.std() > 20 and not_white > 0.05 and colours > 100, (img.std(), not_white, colours)

    # the page's numbers are the runs' own tables
    for run in (expert, brake):
        s = pd.read_csv(run / "summary.csv", keep_default_na=False, na_values=[""]).set_index("weather")
        assert f"<td>{run.name}</td>" in text
        assert f'<td class="n">{fmt_pm(s.at["all", "ds_mean"], s.at["all", "ds_std"])}</td>' in text
    assert '<td class="n">0.0 ± 0.0</td>' in text and '<td class="n">100.0</td>' in text  # brake's SR, expert's
    assert "brake: per seed (4 rows), failed episodes (4)" in text  # (all, ClearNoon) x 2 seeds; 2 routes x 2 seeds


def test_a_page_whose_figures_do_not_decode_is_caught(browser, runs, tmp_path):
    """The figure check can fail: the same page with its PNGs cut short loads none of them."""
    expert, _ = runs
    out = tmp_path / "report"
    assert main(["report", str(expert), "--out", str(out), "--no-progress"]) == 0
    broken = tmp_path / "broken.html"
    broken.write_text(re.sub(r'base64,([A-Za-z0-9+/]{40})[A-Za-z0-9+/=]*"', r'base64,\1"', (out / "index.html")
                             .read_text()))  # fmt: skip
    assert loaded_figures(out / "index.html", tmp_path / "profile") == (3, 3)
    assert loaded_figures(broken, tmp_path / "profile") == (0, 3)


def test_report_figures_are_those_of_the_runs_tables():
    """Summary, per-seed and per-km figures of the committed policy study equal its files; the
    routes drawn are the planned routes of exactly its failed episodes."""
    cilpp, att = read_runs([STUDY / "cilpp", STUDY / "att-loss"])
    assert (cilpp.label, att.label) == ("cilpp", "att-loss")
    for run in (cilpp, att):
        written = pd.read_csv(run.folder / "summary.csv", keep_default_na=False)
        pd.testing.assert_frame_equal(run.summary, written, check_dtype=False, rtol=1e-12)
        per_seed = pd.read_csv(run.folder / "per_seed.csv", keep_default_na=False)
        pd.testing.assert_frame_equal(run.per_seed, per_seed, check_dtype=False, rtol=1e-12)
        ep, inf = read_episodes(run.folder), read_infractions(run.folder)  # the run's figures, as LB 2.x writes them
        lb = leaderboard_results(ep, inf, len(ep), "lb2", ["carla_camera"])["_checkpoint"]["global_record"]
        assert run.per_km == pytest.approx({k: lb["infractions"][LB_KEY[k]] for k in run.per_km}, abs=5e-4)
        assert set(run.per_km) == set(LB_KEY) - {"outside_route_lanes", "yield_emergency_vehicle"}
        failed = run.episodes[run.episodes.success == 0].groupby("route_id").size()
        assert [(i, n) for i, _, n in run.routes] == list(failed.items()) and sum(failed) == run.n_failed == 150
        suite = load_suite("nocrash-town02-busy-newweather")
        for i, xy, _ in run.routes[:3]:
            s = suite.routes[i]
            np.testing.assert_array_equal(xy, plan_route("town02", s.start_lane, s.start_pos_m, s.goal_lane,
                                                         s.goal_pos_m).xy)  # fmt: skip
    assert cilpp.per_km["collision_vehicle"] > att.per_km["collision_vehicle"] > 0
    assert set(INFRACTION_CLASSES) <= set(CLASS_STYLE)  # (outside route lanes has a map marker too)


def test_map_draws_the_failed_routes_and_the_infractions_and_nothing_else():
    town = load_map("town02")
    suite = load_suite("quickstart")
    s = suite.routes[0]
    route = FailedRoute(0, plan_route("town02", s.start_lane, s.start_pos_m, s.goal_lane, s.goal_pos_m).xy, 2)
    none = pd.DataFrame({"type": [], "x": [], "y": []})
    event = pd.DataFrame({"type": ["collision_pedestrian"], "x": [route.xy[50, 0]], "y": [route.xy[50, 1]]})

    def count(png: bytes, hue: str) -> int:
        """Pixels of the first route's colour (blue, C0) or of a pedestrian collision's (red)."""
        b, g, r = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR).astype(int).transpose(2, 0, 1)
        return int(((b - r > 60) if hue == "blue" else ((r - b > 100) & (r - g > 100))).sum())

    empty, with_route, with_event = (map_figure(town, r, e, "t") for r, e in (([], none), ([route], none),
                                                                              ([route], event)))  # fmt: skip
    assert count(empty, "blue") == 0 and count(with_route, "blue") > 600  # 189 m at 2.3 px/m, 2 px wide
    assert count(with_route, "red") == 0 and count(with_event, "red") > 20


def test_damaged_or_disagreeing_tables_are_one_line_errors(runs, tmp_path):
    _, brake = runs
    bad = tmp_path / "brake"
    shutil.copytree(brake, bad)
    assert read_run(bad).notes == ()  # as written: fine
    (bad / "manifest.json").unlink()  # tables only: read from episodes.csv, routes from the packaged suite
    run = read_run(bad)
    assert (run.suite, run.town, run.agent, run.weathers) == ("quickstart", "town02", "brake", ("ClearNoon",))
    assert [i for i, _, _ in run.routes] == [0, 1] and "no manifest.json" in run.notes[0]
    summary = pd.read_csv(bad / "summary.csv")
    summary.loc[0, "ds_mean"] = 12.5
    summary.to_csv(bad / "summary.csv", index=False)
    with pytest.raises(SumodriveError, match=r"summary.csv: ds_mean of weather all is 12.5, but .* gives 0"):
        read_run(bad)
    (bad / "manifest.json").write_text('{"suite": {"name": "quickstart"}, "agent": {"name": "brake"}}')
    with pytest.raises(SumodriveError, match=r"manifest.json lacks 'scoring'; .*delete it to report the tables"):
        read_run(bad)
    (bad / "manifest.json").unlink()
    episodes = pd.read_csv(bad / "episodes.csv", dtype=str, keep_default_na=False)
    episodes.loc[1, "success"] = "yes"
    episodes.to_csv(bad / "episodes.csv", index=False)
    with pytest.raises(SumodriveError, match="line 3: field 'success' must be a valid integer"):  # the schema's
        read_run(bad)
    (bad / "episodes.csv").write_text("route_id,weather\n0,ClearNoon\n")
    with pytest.raises(SumodriveError, match=r"episodes.csv is damaged \(no column suite, seed, agent, status"):
        read_run(bad)


def report_error(capsys, *args: str) -> str:
    assert main(["report", *args, "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: "), err
    return err[0]


def test_bad_run_folders_and_outputs_are_refused_and_nothing_is_lost(runs, tmp_path, capsys):
    expert, brake = runs
    out = tmp_path / "out"
    assert "does not exist" in report_error(capsys, str(tmp_path / "nowhere"), "--out", str(out))
    (tmp_path / "file.csv").write_text("x\n")
    assert "is a file, not a run folder" in report_error(capsys, str(tmp_path / "file.csv"), "--out", str(out))
    (tmp_path / "empty").mkdir()
    assert "is not a run folder (no episodes.csv)" in report_error(capsys, str(tmp_path / "empty"), "--out", str(out))
    msg = report_error(capsys, str(expert.parent), "--out", str(out))
    assert "holds 2: pass those" in msg and str(brake) in msg and str(expert) in msg
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "manifest.json").write_text('{"appearance_version": 1, "by_weather": {}}')
    assert "is a dataset" in report_error(capsys, str(tmp_path / "data"), "--out", str(out))
    assert "given twice" in report_error(capsys, str(expert), str(expert), "--out", str(out))
    assert "--labels names 1 run(s) but 2" in report_error(capsys, str(expert), str(brake), "--labels", "a")
    assert not out.exists()

    out.mkdir()
    (out / "notes.txt").write_text("mine")
    msg = report_error(capsys, str(brake), "--out", str(out))
    assert "is not empty and holds no report" in msg and "--force" in msg
    assert sorted(os.listdir(out)) == ["notes.txt"]
    run_copy = tmp_path / "run-copy"
    shutil.copytree(brake, run_copy)
    before = {p.name: p.read_bytes() for p in run_copy.iterdir() if p.is_file()}
    assert "holds an evaluation run" in report_error(capsys, str(expert), "--out", str(run_copy), "--force")
    assert {p.name: p.read_bytes() for p in run_copy.iterdir() if p.is_file()} == before

    assert main(["report", str(brake), "--out", str(out), "--force", "--no-progress"]) == 0
    assert (out / "notes.txt").read_text() == "mine" and (out / "index.html").is_file()
    assert main(["report", str(brake), "--out", str(out), "--no-progress"]) == 0  # a previous report: rewritten
    page = (out / "index.html").read_bytes()
    assert main(["report", str(brake), "--out", str(out), "--no-progress"]) == 0
    assert (out / "index.html").read_bytes() == page  # the same command gives the same bytes
    assert "wrote" in capsys.readouterr().out

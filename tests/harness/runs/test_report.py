"""``sumodrive report``: a real page from real runs, opened in headless Chromium; its numbers are the
runs' own tables, its maps the runs' own trajectories; its text is readable at the page's scale;
bad folders and outputs give one-line errors and nothing written is lost."""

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
from matplotlib.backends.backend_agg import FigureCanvasAgg as FigureCanvas
from matplotlib.text import Text

from sumodrive.harness.cli import main
from sumodrive.harness.core.config import load_suite
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.maps.mapinfo import load_map, plan_route
from sumodrive.harness.runs import report_figures as F
from sumodrive.harness.runs.leaderboard import LB_KEY, leaderboard_results
from sumodrive.harness.runs.report import (
    INFRACTION_CLASSES,
    LB_CLASSES,
    Drive,
    MapRoute,
    fmt_pm,
    read_run,
    read_runs,
    scoring_warning,
)
from sumodrive.harness.runs.report_figures import CLASS_STYLE, map_figure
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


@pytest.fixture(scope="module")
def expert_lb2(tmp_path_factory) -> Path:
    """The expert's quickstart run scored (and detected) as Leaderboard 2.0."""
    out = tmp_path_factory.mktemp("report-lb2") / "expert-lb2"
    evaluate(RunConfig(agent="expert", seeds=(0,), workers=0, scoring="lb2", out=out))
    return out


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


def body_attrs(dom: str) -> dict[str, str]:
    """The ``data-*`` attributes the page's script set on <body> in Chromium."""
    body = re.search(r"<body[^>]*>", dom)
    assert body, dom[:500]
    attrs = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', body.group(0)))
    assert "figures-loaded" in attrs, f"the page's script did not run: {body.group(0)}"
    return attrs


def loaded_figures(page: Path, profile: Path) -> tuple[int, int]:
    """(figures decoded, images on the page) as the page's own script counted them in Chromium."""
    attrs = body_attrs(chromium(page, profile, "--dump-dom").stdout)
    return int(attrs["figures-loaded"]), int(attrs["figures-total"])


def route_rows(dom: str) -> list[list[str]]:
    """The cells of each body row of the page's route table (``<table id="routes">``)."""
    table = re.search(r'<table id="routes">.*?</table>', dom, re.S)
    assert table, "no route table"
    body = table.group(0).split("<tbody>", 1)[1]
    return [[re.sub(r"<[^>]+>", "", c) for c in re.findall(r"<td[^>]*>(.*?)</td>", row, re.S)]
            for row in re.findall(r"<tr[^>]*>(.*?)</tr>", body, re.S)]  # fmt: skip


def map_attrs(dom: str) -> dict[str, dict[str, str]]:
    """{run label: the data-* attributes of its map figure}."""
    out = {}
    for fig in re.findall(r'<figure class="map"[^>]*>', dom):
        attrs = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', fig))
        out[attrs["run"]] = attrs
    return out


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
    marker = json.loads((out / "report.json").read_text())
    assert marker["figures"] == ["scores", "infractions", "map expert", "map brake"]
    assert marker["warnings"] == [] and "scoring-warning" not in text  # both lb1
    dom = chromium(page, tmp_path / "profile", "--window-size=1280,2400", "--dump-dom").stdout
    attrs = body_attrs(dom)
    assert (attrs["figures-loaded"], attrs["figures-total"]) == ("4", "4")
    # readable at the page's scale: no figure shrunk, no text under 11 px (CSS or in the figures)
    assert attrs["min-image-scale"] == "1.000" and float(attrs["min-font-px"]) >= 11, attrs

    # the route table: a row per route and run, the runs' own statuses, scores and counts
    rows = route_rows(dom)
    assert [r[:4] for r in rows] == [["r0", "expert", "1", "Completed"], ["r0", "brake", "2", "Timeout ×2"],
                                     ["r1", "expert", "1", "Completed"], ["r1", "brake", "2", "Timeout ×2"]]
    for (name, run), row in zip([("r0", expert), ("r0", brake), ("r1", expert), ("r1", brake)], rows, strict=True):
        ep = read_episodes(run)
        g = ep[ep.route_id == int(name[1:])]
        assert row[4:6] == [f"{g.route_completion.mean():.1f}", f"{g.driving_score.mean():.1f}"]
    head = re.findall(r"<th>(.*?)</th>", re.search(r'<table id="routes"><thead>(.*?)</thead>', dom).group(1))
    assert head[:6] == ["route", "run", "episodes", "status", "RC", "DS"] and "route timeout" in head
    assert [r[head.index("route timeout")] for r in rows] == ["0", "2", "0", "2"]  # the brake's timeouts, by route
    # every map draws the run's trajectories: one per distinct drive of the run's step logs
    maps = map_attrs(dom)
    for run in (expert, brake):
        ep = read_episodes(run)
        distinct = len(set(zip(ep.route_id, ep.trajectory_sha256, strict=True)))
        assert maps[run.name] == {"run": run.name, "trajectories": str(distinct), "routes": "2"} and distinct >= 2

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


def test_runs_scored_by_different_leaderboard_versions_get_a_visible_warning(browser, runs, expert_lb2, tmp_path,
                                                                             capsys):  # fmt: skip
    expert, _ = runs
    out = tmp_path / "report"
    assert main(["report", str(expert), str(expert_lb2), "--out", str(out), "--no-progress"]) == 0
    assert "warning: These runs were scored by different Leaderboard versions" in capsys.readouterr().out
    dom = chromium(out / "index.html", tmp_path / "profile", "--dump-dom").stdout
    warning = re.search(r'<p class="warning" id="scoring-warning">(.*?)</p>', dom, re.S)
    assert warning, "no warning on the page"
    assert "lb1 (Leaderboard 1.0): expert; lb2 (Leaderboard 2.0): expert-lb2" in warning.group(1)
    assert dom.index("scoring-warning") < dom.index('<h2 id="runs">')  # at the top, before any figure
    assert json.loads((out / "report.json").read_text())["warnings"] == [scoring_warning(read_runs([expert,
                                                                                                    expert_lb2]))]
    # the same version twice: no warning
    assert scoring_warning(read_runs([expert, runs[1]])) == ""
    shot = tmp_path / "shot.png"
    chromium(out / "index.html", tmp_path / "profile", "--window-size=1280,600", f"--screenshot={shot}")
    img = cv2.imread(str(shot)).astype(int)
    b, g, r = img.transpose(2, 0, 1)
    assert ((r > 240) & (g > 235) & (b > 190) & (b < 215)).sum() > 20000  # the warning's yellow box is in view


def test_a_run_without_step_logs_says_so_on_its_map(browser, runs, tmp_path):
    """No steps/ folder: the map says no trajectory is drawn (a note on it and in its caption), and
    the page still has its route table; one log missing: that one is named as not drawn."""
    _, brake = runs
    bare = tmp_path / "brake"
    shutil.copytree(brake, bare)
    shutil.rmtree(bare / "steps")
    run = read_run(bare)
    assert run.drives == () and run.map_note == "no step log for 4 of 4 driven episodes, no steps/ folder: no " \
        "trajectory drawn" and run.map_note in run.notes  # fmt: skip
    out = tmp_path / "report"
    assert main(["report", str(bare), "--out", str(out), "--no-progress"]) == 0
    dom = chromium(out / "index.html", tmp_path / "profile", "--dump-dom").stdout
    assert map_attrs(dom)["brake"]["trajectories"] == "0"
    caption = re.search(r'<figure class="map".*?<figcaption>(.*?)</figcaption>', dom, re.S).group(1)
    assert "no step log for 4 of 4 driven episodes" in caption and len(route_rows(dom)) == 2
    shutil.copytree(brake / "steps", bare / "steps")
    (bare / "steps" / "1_ClearNoon_0.csv.gz").unlink()
    run = read_run(bare)
    ep = run.episodes.set_index(["route_id", "seed"])
    # the brake stands still: seed 1's drive of route 1 is seed 0's (same hash), so it is drawn from its log
    assert ep.at[(1, 0), "trajectory_sha256"] == ep.at[(1, 1), "trajectory_sha256"]
    assert run.map_note == "" and len(run.drives) == 2
    (bare / "steps" / "1_ClearNoon_1.csv.gz").unlink()
    run = read_run(bare)
    assert run.map_note == "no step log for 2 of 4 driven episodes: their trajectories are not drawn"
    assert [d.route_id for d in run.drives] == [0]
    (bare / "steps" / "0_ClearNoon_0.csv.gz").write_bytes(b"not gzip")
    (bare / "steps" / "0_ClearNoon_1.csv.gz").write_bytes(b"not gzip")
    assert read_run(bare).map_note == ("no step log for 2 of 4 driven episodes: their trajectories are not drawn; 2 "
                                       "step log(s) damaged, not drawn: 0_ClearNoon_0.csv.gz, 0_ClearNoon_1.csv.gz")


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
        counted = [k for k in run.per_km if k != "outside_route_lanes"]
        assert run.per_km == pytest.approx({k: lb["infractions"][LB_KEY[k]] for k in counted} | {
            "outside_route_lanes": run.per_km["outside_route_lanes"]}, abs=5e-4)  # fmt: skip
        km = (ep.route_length_m * ep.route_completion).sum() / 1e5  # LB 2.x: the km outside, not per km
        outside = run.per_km["outside_route_lanes"]
        assert outside > 0 and outside * km == pytest.approx(lb["infractions"]["outside_route_lanes"], abs=2e-3)
        # every class the Leaderboard counts, but the one sumodrive cannot see (no emergency vehicles)
        assert set(run.per_km) == set(LB_CLASSES) - {"yield_emergency_vehicle"} == set(LB_KEY) - {
            "yield_emergency_vehicle"}  # fmt: skip
        failed = run.episodes[run.episodes.success == 0].groupby("route_id").size()
        assert [(r.route_id, r.n_failed, r.n_episodes) for r in run.routes] == [(i, n, 6) for i, n in failed.items()]
        assert sum(failed) == run.n_failed == 150
        suite = load_suite("nocrash-town02-busy-newweather")
        for r in run.routes[:3]:
            s = suite.routes[r.route_id]
            np.testing.assert_array_equal(r.xy, plan_route("town02", s.start_lane, s.start_pos_m, s.goal_lane,
                                                           s.goal_pos_m).xy)  # fmt: skip
        # the trajectories are the step logs' own, one per episode (each drove its own)
        assert len(run.drives) == 150 and run.map_note == ""
        first = run.episodes.iloc[0]
        log = pd.read_csv(run.folder / "steps" / f"{first.route_id}_{first.weather}_{first.seed}.csv.gz")
        np.testing.assert_allclose(run.drives[0].xy, log[["x_m", "y_m"]].to_numpy(), rtol=0, atol=1e-12)
    assert cilpp.per_km["collision_vehicle"] > att.per_km["collision_vehicle"] > 0
    assert set(INFRACTION_CLASSES) <= set(CLASS_STYLE)  # (outside route lanes has a map marker too)
    assert LB_CLASSES[:9] == ("collision_pedestrian", "collision_vehicle", "collision_layout", "red_light",
                              "stop_sign", "outside_route_lanes", "route_deviation", "timeout", "agent_blocked")


def decoded(png: bytes) -> np.ndarray:
    return cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR).astype(int)


def test_map_draws_the_routes_the_trajectories_and_the_infractions_and_nothing_else():
    town = load_map("town02")
    suite = load_suite("quickstart")
    s = suite.routes[0]
    route = MapRoute(0, plan_route("town02", s.start_lane, s.start_pos_m, s.goal_lane, s.goal_pos_m).xy, 2, 2)
    none = pd.DataFrame({"type": [], "x": [], "y": []})
    event = pd.DataFrame({"type": ["collision_pedestrian"], "x": [route.xy[50, 0]], "y": [route.xy[50, 1]]})

    def count(png: bytes, hue: str) -> int:
        """Pixels of the first failed route's colour (blue, C0) or of a pedestrian collision's (red)."""
        b, g, r = decoded(png).transpose(2, 0, 1)
        return int(((b - r > 30) if hue == "blue" else ((r - b > 100) & (r - g > 100))).sum())

    empty, with_route, with_event = (map_figure(town, r, [], e, "t") for r, e in (([], none), ([route], none),
                                                                                  ([route], event)))  # fmt: skip
    legend = count(empty, "blue")  # the legend's own samples of the colours
    assert count(with_route, "blue") - legend > 600  # 189 m at 3 px/m, 5 pt wide
    assert count(with_route, "red") == count(empty, "red") and count(with_event, "red") > count(empty, "red") + 20


def test_a_drive_that_cuts_into_a_building_is_drawn_where_it_drove():
    """The trajectory, not only the planned route: a drive straight through a building's footprint
    shows there in the trajectory's colour; without it the spot is the building's beige."""
    town = load_map("town02")
    footprint = np.asarray(town.scenery.buildings[0][0], float)
    c = footprint.mean(axis=0)
    drive = Drive(0, np.array([c - [12.0, 0.0], c, c + [12.0, 0.0]]), True)
    none = pd.DataFrame({"type": [], "x": [], "y": []})
    pixels = {}
    for name, drives in (("with", [drive]), ("without", [])):
        fig = F.draw_map(town, [], drives, none, "t")
        x, y = fig.axes[0].transData.transform(c)
        img = decoded(F.png_bytes(fig))
        row, col = int(round(img.shape[0] - y)), int(round(x))
        pixels[name] = img[row - 1:row + 2, col - 1:col + 2, ::-1].reshape(-1, 3)  # RGB, 3 x 3 around the point
    beige = np.array([int(F.BUILDING[i:i + 2], 16) for i in (1, 3, 5)])
    trajectory = np.array(F.darker(F.ROUTE_COLOURS[0])) * 255
    assert np.abs(pixels["without"] - beige).max() <= 6, pixels  # the building, all round the point
    assert np.abs(pixels["with"] - trajectory).max(axis=1).min() <= 12, pixels  # the line, through it


def test_every_text_of_every_figure_is_at_least_11_px():
    """The page shows figures at their own size (checked in Chromium above), so a font of
    ``MIN_FONT_PT`` at ``DPI`` is its size on the page: every label, tick, legend, title, note and
    the scale bar of the three kinds of figure."""
    cilpp, att = read_runs([STUDY / "cilpp", STUDY / "att-loss"])
    runs = [cilpp, att]
    town = load_map("town02")
    events = cilpp.infractions[cilpp.infractions["type"].isin(INFRACTION_CLASSES)]
    figs = {
        "scores": F.draw_scores([F.RunScores(r.label, r.per_seed, r.summary) for r in runs]),
        "per km": F.draw_infractions([r.label for r in runs], [r.per_km for r in runs], list(INFRACTION_CLASSES)),
        "map": F.draw_map(town, cilpp.routes, cilpp.drives, events, "a title", "a note"),
    }
    assert F.MIN_FONT_PX >= 11
    for name, fig in figs.items():
        FigureCanvas(fig).draw()
        texts = [t for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()]
        assert len(texts) > 8, name
        small = [(t.get_text(), t.get_fontsize()) for t in texts if t.get_fontsize() * F.DPI / 72 < 11]
        assert not small, (name, small)
    map_texts = {t.get_text() for t in figs["map"].findobj(Text)}
    assert {"50 m", "a note", "r0 ×6/6"} <= map_texts  # the scale bar, the note, a route's name


def test_damaged_or_disagreeing_tables_are_one_line_errors(runs, tmp_path):
    _, brake = runs
    bad = tmp_path / "brake"
    shutil.copytree(brake, bad)
    assert read_run(bad).notes == ()  # as written: fine
    (bad / "manifest.json").unlink()  # tables only: read from episodes.csv, routes from the packaged suite
    run = read_run(bad)
    assert (run.suite, run.town, run.agent, run.weathers) == ("quickstart", "town02", "brake", ("ClearNoon",))
    assert [r.route_id for r in run.routes] == [0, 1] and "no manifest.json" in run.notes[0]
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

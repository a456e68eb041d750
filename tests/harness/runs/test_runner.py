"""The benchmark runner on real SUMO runs: determinism across workers and backends, resume after
``kill -9``, a crashing agent, and refusal of a changed suite or agent."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

from sumodrive.harness.cli import main
from sumodrive.harness.core.config import load_suite
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.runs.results import EPISODE_COLUMNS, WALL_CLOCK_COLUMNS
from sumodrive.harness.runs.runner import RunConfig, evaluate, plan
from tests.harness.procs import kill_group, left_behind, process_group

REPO = Path(__file__).resolve().parents[3]


def write_suite(path: Path, seeds=(0, 1), description: str = "test suite") -> Path:
    """Two short town02 routes (quickstart's), regular traffic, one weather."""
    raw = yaml.safe_load(load_suite("quickstart").path.read_text())
    raw.update(seeds=list(seeds), description=description)
    path.write_text(yaml.safe_dump(raw))
    return path


def driving_columns(folder: Path) -> pd.DataFrame:
    frame = pd.read_csv(folder / "episodes.csv", keep_default_na=False)
    return frame.drop(columns=list(WALL_CLOCK_COLUMNS))


@pytest.fixture(scope="module")
def suite_file(tmp_path_factory) -> Path:
    return write_suite(tmp_path_factory.mktemp("suite") / "tiny.yaml")


@pytest.fixture(scope="module")
def reference(suite_file, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("ref")
    report = evaluate(RunConfig(suite=str(suite_file), agent="expert", workers=1, out=out))
    assert len(report.ran) == 4 and not report.failed
    return out


def test_plan_order_and_validation(suite_file):
    suite = load_suite(suite_file)
    keys = plan(suite, seeds=[1, 0], routes=[1, 0], weathers=["WetNoon", "ClearNoon"])
    # route, then the suite's weather order (ClearNoon is the suite's), then seed
    assert [str(k) for k in keys[:4]] == ["0:ClearNoon:0", "0:ClearNoon:1", "0:WetNoon:0", "0:WetNoon:1"]
    with pytest.raises(SumodriveError, match="routes 0-1"):
        plan(suite, routes=[5])
    with pytest.raises(SumodriveError, match="unknown weather"):
        plan(suite, weathers=["Snow"])


def test_reference_rows(reference):
    frame = pd.read_csv(reference / "episodes.csv", keep_default_na=False)
    assert list(frame.columns[: len(EPISODE_COLUMNS)]) == list(EPISODE_COLUMNS)
    assert list(zip(frame.route_id, frame.weather, frame.seed, strict=True)) == [
        (0, "ClearNoon", 0), (0, "ClearNoon", 1), (1, "ClearNoon", 0), (1, "ClearNoon", 1),
    ]  # fmt: skip
    assert (frame.steps > 0).all() and frame.trajectory_sha256.str.len().eq(64).all()
    # traffic depends on the seed: the two seeds of a route drive differently
    assert frame.trajectory_sha256.nunique() == 4


def test_same_command_twice_is_identical(reference, suite_file, tmp_path):
    rc = main(["evaluate", "--suite", str(suite_file), "--agent", "expert", "--out", str(tmp_path), "--no-progress"])
    assert rc == 0
    pd.testing.assert_frame_equal(driving_columns(tmp_path), driving_columns(reference))


def test_rerun_in_same_folder_skips_everything(reference, suite_file):
    before = (reference / "episodes.csv").read_bytes()
    report = evaluate(RunConfig(suite=str(suite_file), agent="expert", workers=1, out=reference))
    assert report.ran == () and len(report.skipped) == 4
    assert (reference / "episodes.csv").read_bytes() == before  # wall-clock column included: nothing re-ran


def test_two_workers_match_one(reference, suite_file, tmp_path):
    report = evaluate(RunConfig(suite=str(suite_file), agent="expert", workers=2, out=tmp_path))
    assert len(report.ran) == 4
    pd.testing.assert_frame_equal(driving_columns(tmp_path), driving_columns(reference))


def test_ray_backend_matches_local(reference, suite_file, tmp_path):
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        report = evaluate(RunConfig(suite=str(suite_file), agent="expert", backend="ray", workers=2, out=tmp_path))
    finally:
        ray.shutdown()
    assert len(report.ran) == 4 and not report.failed
    pd.testing.assert_frame_equal(driving_columns(tmp_path), driving_columns(reference))


def test_kill_9_then_resume_gives_the_uninterrupted_rows(reference, suite_file, tmp_path):
    cmd = [sys.executable, "-m", "sumodrive", "evaluate", "--suite", str(suite_file), "--agent", "expert",
           "--out", str(tmp_path), "--workers", "1", "--no-progress"]  # fmt: skip
    proc = subprocess.Popen(cmd, cwd=REPO, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    journal = tmp_path / "episodes"
    deadline = time.monotonic() + 120
    try:
        while not (journal.exists() and list(journal.glob("*.json"))):
            assert proc.poll() is None, "the run ended before any episode was recorded"
            assert time.monotonic() < deadline
            time.sleep(0.02)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the CLI and its pool workers
        proc.wait()
    done_at_kill = len(list(journal.glob("*.json")))
    assert 1 <= done_at_kill < 4, "the kill must land mid-run"
    report = evaluate(RunConfig(suite=str(suite_file), agent="expert", workers=1, out=tmp_path))
    assert len(report.skipped) == done_at_kill and len(report.ran) == 4 - done_at_kill
    pd.testing.assert_frame_equal(driving_columns(tmp_path), driving_columns(reference))
    assert len(pd.read_csv(tmp_path / "infractions.csv")) == len(pd.read_csv(reference / "infractions.csv"))
    assert not list(tmp_path.rglob("*.tmp")), "temporary files of the killed run are cleaned up"


def test_crashing_agent_fails_one_route_only(reference, suite_file, tmp_path, capsys):
    agent = "tests.harness.runs.crashing_agent:CrashOnRoute1"
    rc = main(["evaluate", "--suite", str(suite_file), "--agent", agent, "--out", str(tmp_path), "--workers", "2",
               "--seeds", "0", "--no-progress"])  # fmt: skip
    assert rc == 1
    err = capsys.readouterr().err
    assert "1 episode(s) failed: 1:ClearNoon:0" in err and "0:ClearNoon" not in err
    got, ref = driving_columns(tmp_path), driving_columns(reference)
    ref = ref[ref.seed == 0].reset_index(drop=True)
    assert got.status[got.route_id == 1].str.startswith("Failed - Agent error: ").all()
    assert got.error[got.route_id == 1].str.contains("deliberate crash on route 1").all()
    assert (got.driving_score[got.route_id == 1] == 0).all()
    ok = got.route_id == 0
    same = [c for c in got.columns if c not in ("agent", "error")]
    pd.testing.assert_frame_equal(got.loc[ok, same], ref.loc[ok, same])
    assert set(got.agent[ok]) == {"crash_on_route1"}
    # the failure is reproducible: replaying it gives the same error
    assert main(["replay", str(tmp_path), "--episode", "1:ClearNoon:0", "--check"]) == 0
    assert "Failed - Agent error" in capsys.readouterr().out


@pytest.mark.parametrize(("agent", "message"), [
    ("NaNSteerOnRoute1", "Failed - Agent error: non-finite control at step 5: steer=nan, throttle=0.5, brake=0.0"),
    ("DictOnRoute1", "Failed - Agent error: act() returned dict {'steer': 0.0"),
    ("ExitOnRoute1", "Failed - Agent error: agent ExitOnRoute1.act called sys.exit(3)"),
])  # fmt: skip
def test_an_agent_output_that_is_not_a_finite_control_is_the_agents_error(agent, message, suite_file, tmp_path,
                                                                          capsys):  # fmt: skip
    """A NaN control (which clipping keeps) or a dict from ``act()`` fails that episode as the
    agent's error at that step -- not a timeout with a NaN pose and no infraction -- and the run
    folder stays readable: rescore and replay --check work on it."""
    rc = main(["evaluate", "--suite", str(suite_file), "--agent", f"tests.harness.runs.crashing_agent:{agent}",
               "--out", str(tmp_path), "--workers", "0", "--seeds", "0", "--routes", "1", "--no-progress"])  # fmt: skip
    assert rc == 1
    got = pd.read_csv(tmp_path / "episodes.csv")
    assert got.status[0].startswith(message)
    capsys.readouterr()
    assert main(["rescore", str(tmp_path), "--scoring", "lb21"]) == 0
    assert main(["replay", str(tmp_path), "--episode", "1:ClearNoon:0", "--check"]) == 0
    assert "identical" in capsys.readouterr().out


def test_every_agent_built_is_closed_and_a_failing_close_is_that_episodes_error(suite_file, tmp_path):
    from tests.harness.runs import crashing_agent

    crashing_agent.CLOSED.clear()
    report = evaluate(RunConfig(suite=str(suite_file), agent="tests.harness.runs.crashing_agent:ClosingExpert",
                                seeds=(0,), out=tmp_path, workers=0))  # fmt: skip
    assert crashing_agent.CLOSED == [None, 0, 1]  # the probe, then each episode's agent once it drove
    got = report.episodes.set_index("route_id")
    assert got.status[0] == "Completed"
    assert got.status[1].startswith("Failed - Agent error: agent closing_expert close() raised RuntimeError: "
                                    "deliberate close failure after route 1")  # fmt: skip


def test_an_agent_whose_sensors_are_not_sensors_is_refused_in_one_line(suite_file, tmp_path, capsys):
    rc = main(["evaluate", "--suite", str(suite_file), "--agent", "tests.harness.runs.crashing_agent:NoSensors",
               "--out", str(tmp_path / "run"), "--workers", "0", "--no-progress"])  # fmt: skip
    err = capsys.readouterr().err
    assert rc != 0 and "sensors() returned None, not a Sensors" in err and "Traceback" not in err
    assert not (tmp_path / "run").exists()


def test_changed_suite_or_agent_is_refused(tmp_path, capsys):
    suite = write_suite(tmp_path / "s.yaml", seeds=(0,))
    out = tmp_path / "run"
    evaluate(RunConfig(suite=str(suite), agent="brake", routes=(0,), out=out, workers=0))
    with pytest.raises(SumodriveError, match="agent 'brake'"):
        evaluate(RunConfig(suite=str(suite), agent="expert", routes=(0,), out=out, workers=0))
    with pytest.raises(SumodriveError, match="scored with lb1"):
        evaluate(RunConfig(suite=str(suite), agent="brake", routes=(0,), out=out, workers=0, scoring="lb2"))
    write_suite(suite, seeds=(0,), description="edited")
    rc = main(["evaluate", "--suite", str(suite), "--agent", "brake", "--routes", "0", "--out", str(out),
               "--workers", "0", "--no-progress"])  # fmt: skip
    assert rc == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "the suite changed" in err and "Traceback" not in err


def test_a_dying_worker_fails_its_episodes_only(reference, suite_file, tmp_path):
    agent = "tests.harness.runs.crashing_agent:DieOnRoute1"
    report = evaluate(RunConfig(suite=str(suite_file), agent=agent, seeds=(0,), workers=1, out=tmp_path))
    assert [str(k) for k, _ in report.failed] == ["1:ClearNoon:0"]
    assert report.failed[0][1].startswith("Failed - Simulation error: the worker process died")
    got, ref = driving_columns(tmp_path), driving_columns(reference)
    ref = ref[ref.seed == 0].reset_index(drop=True)
    ok = got.route_id == 0
    same = [c for c in got.columns if c not in ("agent", "error")]
    pd.testing.assert_frame_equal(got.loc[ok, same], ref.loc[ok, same])


def test_a_weather_blind_agent_runs_each_route_and_seed_once(tmp_path, monkeypatch):
    import sumodrive.harness.runs.runner as runner

    calls = []
    real = runner.run_task
    monkeypatch.setattr(runner, "run_task", lambda task, *rest: (calls.append(task.key), real(task, *rest))[1])
    suite = write_suite(tmp_path / "one.yaml", seeds=(0,))
    weathers = ("ClearNoon", "WetSunset")
    report = evaluate(RunConfig(suite=str(suite), agent="brake", routes=(0,), weathers=weathers, out=tmp_path / "o",
                                workers=0, progress=False))  # fmt: skip
    assert len(calls) == 1 and len(report.ran) == 2  # one SUMO run, recorded for both weathers
    frame = pd.read_csv(tmp_path / "o" / "episodes.csv", keep_default_na=False)
    assert sorted(frame.weather) == sorted(weathers)
    assert frame.trajectory_sha256.nunique() == 1 and frame.status.nunique() == 1
    # the shared run is the one each weather gives on its own
    alone = evaluate(RunConfig(suite=str(suite), agent="brake", routes=(0,), weathers=("WetSunset",),
                               out=tmp_path / "w", workers=0, progress=False))  # fmt: skip
    assert alone.episodes.trajectory_sha256.iloc[0] == frame.trajectory_sha256.iloc[0]


def test_device_is_recorded_and_checked(tmp_path):
    """A non-checkpoint agent ignores ``--device`` (the manifest's device is null); a misspelt
    device is refused before the run folder is made; the worker's task carries the device."""
    import json

    from sumodrive.harness.runs.runner import EpisodeTask

    suite = write_suite(tmp_path / "s.yaml", seeds=(0,))
    out = tmp_path / "run"
    evaluate(RunConfig(suite=str(suite), agent="brake", routes=(0,), out=out, workers=0, device="auto"))
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["device"] is None and manifest["devices"] == []
    with pytest.raises(SumodriveError, match="--device must be cpu, cuda, cuda:N or auto"):
        evaluate(RunConfig(suite=str(suite), agent="brake", routes=(0,), out=tmp_path / "bad", workers=0, device="gpu"))
    assert not (tmp_path / "bad").exists()
    assert EpisodeTask("s", plan(load_suite(suite))[0], "brake", "lb1").device == "cpu"


def _tree(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_out_of_the_wrong_kind_is_refused_and_left_as_it_was(reference, suite_file, tmp_path, capsys):
    """``collect --out`` a run folder, ``evaluate --out`` a dataset, and an ``--out`` that is a
    file: one ``error:`` line each, exit 2, every byte as before."""
    import shutil

    run = tmp_path / "run"
    shutil.copytree(reference, run)
    data = tmp_path / "data"
    assert main(["collect", "--out", str(data), "--town", "town01", "--density", "empty", "--hours", "0.0005",
                 "--image-size", "48", "--no-progress"]) == 0  # fmt: skip
    a_file = tmp_path / "notes.txt"
    a_file.write_text("mine")
    before = _tree(tmp_path)
    capsys.readouterr()
    cases = [
        (["collect", "--out", str(run), "--town", "town01", "--hours", "0.001"], "holds an evaluation run"),
        (["evaluate", "--suite", str(suite_file), "--agent", "brake", "--out", str(data)], "holds a dataset"),
        (["evaluate", "--suite", str(suite_file), "--agent", "brake", "--out", str(a_file)], "is a file"),
        (["collect", "--out", str(a_file), "--town", "town01", "--hours", "0.001"], "is a file"),
        (["render", "--town", "town01", "--out", str(a_file)], "is a file"),
    ]
    for argv, message in cases:
        assert main([*argv, "--no-progress"] if argv[0] != "render" else argv) == 2, argv
        err = capsys.readouterr().err
        assert err.count("error:") == 1 and message in err and "Traceback" not in err, (argv, err)
    assert _tree(tmp_path) == before


def test_damaged_records_of_a_run_are_named_and_rerun_or_refused(reference, suite_file, tmp_path, capsys, caplog):
    """A truncated or empty journal record is kept aside and its episode runs again on resume (the
    tables come out as an uninterrupted run's); a garbage row in episodes.csv and a corrupt or
    missing step log give one line naming the file -- and ``replay --check`` fails without a log."""
    import gzip
    import logging
    import shutil

    run = tmp_path / "run"
    shutil.copytree(reference, run)
    records = sorted((run / "episodes").glob("*.json"))
    records[0].write_text(records[0].read_text()[:40])
    records[1].write_text("")
    records[2].write_text(records[2].read_text().replace('"route_completion": ', '"route_completion": "x", "_": ', 1))
    with caplog.at_level(logging.WARNING):
        assert main(["evaluate", "--suite", str(suite_file), "--agent", "expert", "--out", str(run), "--workers", "1",
                     "--no-progress"]) == 0  # fmt: skip
    damaged = [r.getMessage() for r in caplog.records if "is damaged" in r.getMessage()]
    assert len(damaged) == 3 and all("runs again" in m for m in damaged)
    assert "field 'row.route_completion' must be a valid number, got 'x'" in damaged[2]  # the field, named
    assert sorted(p.name for p in (run / "episodes").glob("*.damaged")) == sorted(p.name + ".damaged"
                                                                                  for p in records[:3])  # fmt: skip
    pd.testing.assert_frame_equal(driving_columns(run), driving_columns(reference))

    lines = (run / "episodes.csv").read_text().splitlines()
    header, fields = lines[0].split(","), lines[2].split(",")
    fields[header.index("seed")] = "x?"
    (run / "episodes.csv").write_text("\n".join([*lines[:2], ",".join(fields), *lines[3:]]) + "\n")
    capsys.readouterr()
    assert main(["rescore", str(run), "--scoring", "lb1"]) == 2
    err = capsys.readouterr().err
    assert err.count("error:") == 1 and "episodes.csv is damaged" in err and "line 3" in err and "Traceback" not in err
    shutil.copy(reference / "episodes.csv", run / "episodes.csv")

    first = pd.read_csv(run / "episodes.csv").iloc[0]
    key = f"{first.route_id}:{first.weather}:{first.seed}"
    target = run / "steps" / f"{first.route_id}_{first.weather}_{first.seed}.csv.gz"
    assert target.exists()
    target.write_bytes(gzip.compress(b"x_m,y_m\n1,2\n")[:20])
    assert main(["replay", str(run), "--episode", key, "--check"]) == 2
    err = capsys.readouterr().err
    assert err.count("error:") == 1 and "is damaged" in err and str(target) in err and "Traceback" not in err
    target.unlink()  # a missing log: the replay is compared with what exists, the recorded hash
    assert main(["replay", str(run), "--episode", key, "--check"]) == 0
    out = capsys.readouterr()
    assert "is missing: the replay is compared with the recorded trajectory_sha256 only" in out.out
    assert "check: identical" in out.out


@pytest.mark.parametrize(("edit", "words"), [
    (lambda r: r[1]["goal"].update(lane="nowhere_0"), "route 1 goal lane 'nowhere_0' is not a drivable lane of town02"),
    (lambda r: r[0]["start"].update(pos_m=5000.0), "route 0 start pos_m 5000 is outside lane"),
    (lambda r: r[0]["goal"].update(pos_m=-1.0), "field 'routes[0].goal.pos_m' must be"),  # the schema's own check
])  # fmt: skip
def test_a_suite_route_off_its_lanes_is_refused_when_the_run_starts(edit, words, tmp_path, capsys):
    path = write_suite(tmp_path / "s.yaml")
    raw = yaml.safe_load(path.read_text())
    edit(raw["routes"])
    path.write_text(yaml.safe_dump(raw))
    rc = main(["evaluate", "--suite", str(path), "--agent", "brake", "--out", str(tmp_path / "run"), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("error:") == 1 and words in err and "Traceback" not in err, err
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize(("how", "rc"), [("SIGKILL main", -9), ("SIGTERM main", 143), ("SIGINT group", 130)])
def test_a_signal_mid_run_leaves_no_process_and_resumes_to_the_same_rows(how, rc, reference, suite_file, tmp_path):
    """Ctrl-C (SIGINT to the group), ``kill`` and ``kill -9`` of the main process of a two-worker
    evaluate: exit 130 / 143 with one line and no traceback from any process, no worker or
    resource tracker left behind, the episodes in flight abandoned rather than driven to their end
    (the run stops now), and the same command again gives the uninterrupted run's rows."""
    import os as os_mod

    agent = "tests.harness.runs.crashing_agent:SlowExpert"  # the expert's trajectory, slower: the signal lands mid-run
    cmd = [sys.executable, "-m", "sumodrive", "evaluate", "--suite", str(suite_file), "--agent", agent,
           "--out", str(tmp_path / "run"), "--workers", "2", "--no-progress"]  # fmt: skip
    ends = tmp_path / "ends"  # SlowExpert leaves a file here for each episode it drives to its end
    ends.mkdir()
    env = {**os_mod.environ, "SUMODRIVE_TEST_ENDS": str(ends)}
    # as from a terminal: a shell that starts a job in the background (as CI may run the tests) makes it
    # ignore SIGINT, and Python keeps an ignored SIGINT ignored
    proc = subprocess.Popen(cmd, cwd=REPO, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))  # fmt: skip
    tmp_path = tmp_path / "run"
    deadline = time.monotonic() + 120
    try:
        while not (len(process_group(proc.pid)) >= 3 and list((tmp_path / "episodes").glob("*.json"))):
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "no worker started or no episode recorded"
            time.sleep(0.05)
        if how == "SIGINT group":
            os.killpg(proc.pid, signal.SIGINT)
        else:
            os.kill(proc.pid, signal.SIGKILL if how == "SIGKILL main" else signal.SIGTERM)
        _out, err = proc.communicate(timeout=60)
        assert proc.returncode == rc, err
        if rc != -9:
            assert err.count("\n") == 1 and "resumes" in err and "Traceback" not in err, err
        assert not left_behind(proc.pid), f"left behind: {process_group(proc.pid)}"
    finally:
        kill_group(proc.pid)
    recorded = len(list((tmp_path / "episodes").glob("*.json")))
    assert recorded < 4, "the run ended before the signal"
    # two episodes were in flight; waiting for them would end both. One may end in the instant the
    # signal lands (driven, not yet recorded), never two
    assert len(list(ends.iterdir())) <= recorded + 1, "the workers drove their episodes on after the signal"
    assert main(["evaluate", "--suite", str(suite_file), "--agent", agent, "--out", str(tmp_path), "--workers", "1",
                 "--no-progress"]) == 0  # fmt: skip
    got, ref = driving_columns(tmp_path), driving_columns(reference)
    pd.testing.assert_frame_equal(got.drop(columns=["agent"]), ref.drop(columns=["agent"]))


def test_a_lost_step_log_is_rebuilt_on_resume(reference, suite_file, tmp_path):
    """``steps/`` deleted: the same evaluate runs those episodes again and writes their logs
    (byte for byte the originals), keeping every record as it was."""
    import shutil

    run = tmp_path / "run"
    shutil.copytree(reference, run)
    shutil.rmtree(run / "steps")
    before = {p.name: p.read_bytes() for p in (run / "episodes").glob("*.json")}
    report = evaluate(RunConfig(suite=str(suite_file), agent="expert", workers=1, out=run))
    assert len(report.rebuilt) == 4 and report.ran == () and report.no_step_log == ()
    assert {p.name: p.read_bytes() for p in (run / "episodes").glob("*.json")} == before
    assert _tree(run / "steps") == _tree(reference / "steps")


def test_a_hung_agent_ends_its_episode_under_the_agent_timeout_and_the_run_goes_on(reference, suite_file, tmp_path,
                                                                                   capsys):  # fmt: skip
    """An ``act()`` that sleeps for ever (route 1): with ``--agent-timeout 2`` its episode ends as
    ``Failed - Agent call timed out`` (the Leaderboard file's ``Failed - Agent crashed``, not its
    route timeout), its worker is ended, the other route drives as the reference, and the run says
    which episodes the limit ended; a replay of it says it need not be bit for bit."""
    import json

    agent = "tests.harness.runs.crashing_agent:SleepOnRoute1"
    rc = main(["evaluate", "--suite", str(suite_file), "--agent", agent, "--out", str(tmp_path), "--workers", "1",
               "--seeds", "0", "--agent-timeout", "2", "--no-progress"])  # fmt: skip
    assert rc == 1
    err = capsys.readouterr().err
    assert "the agent-call limit (--agent-timeout 2 s) ended 1 episode(s): 1:ClearNoon:0" in err
    got, ref = driving_columns(tmp_path), driving_columns(reference)
    assert got.status[1] == ("Failed - Agent call timed out: agent SleepOnRoute1.act did not return within 2 s "
                             "(--agent-timeout) at step 5")  # fmt: skip
    assert got.driving_score[1] == 0 and got.steps[1] == 0
    same = [c for c in got.columns if c not in ("agent", "error")]
    pd.testing.assert_frame_equal(got.loc[[0], same], ref[ref.seed == 0].reset_index(drop=True).loc[[0], same])
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    assert manifest["agent_timeout_s"] == 2 and manifest["agent_timeouts"] == ["1:ClearNoon:0"]
    records = json.loads((tmp_path / "simulation_results.json").read_text())["_checkpoint"]["records"]
    assert [r["status"] for r in records] == ["Completed", "Failed - Agent crashed"]
    assert main(["replay", str(tmp_path), "--episode", "1:ClearNoon:0", "--check", "--no-progress"]) == 0
    out = capsys.readouterr()
    assert "Failed - Agent call timed out" in out.out and "need not replay bit for bit" in out.err


def test_an_agent_looping_for_ever_in_the_cli_process_is_ended_too(reference, suite_file, tmp_path):
    """``--workers 0``: a pure-Python endless loop in ``act()`` (route 0) is ended by the limit; its
    thread stays in the process (it cannot be killed) but the run goes on to route 1 and exits."""
    cmd = [sys.executable, "-m", "sumodrive", "evaluate", "--suite", str(suite_file), "--agent",
           "tests.harness.runs.crashing_agent:LoopOnRoute0", "--out", str(tmp_path), "--workers", "0", "--seeds", "0",
           "--agent-timeout", "2", "--no-progress"]  # fmt: skip
    r = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=300)
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr[-800:]
    got, ref = driving_columns(tmp_path), driving_columns(reference)
    assert got.status[0].startswith("Failed - Agent call timed out: agent LoopOnRoute0.act did not return")
    same = [c for c in got.columns if c not in ("agent", "error")]
    pd.testing.assert_frame_equal(got.loc[[1], same], ref[ref.seed == 0].reset_index(drop=True).loc[[1], same])


def test_one_writer_per_folder(suite_file, tmp_path):
    """A second ``evaluate`` (another seed) or a ``rescore`` of a folder that an ``evaluate`` is
    writing is refused in one line naming that process; so is a ``collect`` into a locked
    dataset. The lock goes with its process (``kill -9``): the same command then runs."""
    from sumodrive.harness.core.lock import LOCK_NAME, folder_lock, holder_pid

    run = tmp_path / "run"
    base = [sys.executable, "-m", "sumodrive", "evaluate", "--suite", str(suite_file), "--agent",
            "tests.harness.runs.crashing_agent:SlowExpert", "--out", str(run), "--workers", "0", "--no-progress"]
    # the first writer holds the folder while the hold file exists, whatever the machine's load
    base = [a.replace("SlowExpert", "Holds") for a in base] + ["--agent-timeout", "0"]
    hold = tmp_path / "hold"
    hold.write_text("")
    env = {**os.environ, "SUMODRIVE_HOLD_FILE": str(hold)}
    first = subprocess.Popen([*base, "--seeds", "0"], cwd=REPO, start_new_session=True, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, env=env)  # fmt: skip
    try:
        deadline = time.monotonic() + 120
        while holder_pid(run / LOCK_NAME) != first.pid:
            assert first.poll() is None, "the first evaluate ended before it was seen holding the lock"
            assert time.monotonic() < deadline
            time.sleep(0.05)
        words = f"{run} is being written by another sumodrive process (pid {first.pid}); wait for it"
        for argv in ([*base, "--seeds", "1"], [sys.executable, "-m", "sumodrive", "rescore", str(run), "--scoring",
                                               "lb2"]):  # fmt: skip
            r = subprocess.run(argv, cwd=REPO, capture_output=True, text=True, timeout=120)
            lines = [ln for ln in r.stderr.splitlines() if "error:" in ln]
            assert r.returncode == 2 and len(lines) == 1 and words in lines[0], r.stderr[-800:]
            assert "Traceback" not in r.stderr
        assert first.poll() is None, "the refusals must land while the first holds the folder"
    finally:
        kill_group(first.pid)
        first.wait()
    hold.unlink()
    assert main(["evaluate", "--suite", str(suite_file), "--agent", "tests.harness.runs.crashing_agent:Holds",
                 "--out", str(run), "--workers", "0", "--seeds", "1", "--routes", "0", "--agent-timeout", "0",
                 "--no-progress"]) == 0  # fmt: skip
    rows = pd.read_csv(run / "episodes.csv")
    assert len(rows) == len(list((run / "episodes").glob("*.json"))) and 1 in set(rows.seed)
    assert not (run / LOCK_NAME).exists()
    data = tmp_path / "data"
    data.mkdir()
    with folder_lock(data):
        r = subprocess.run([sys.executable, "-m", "sumodrive", "collect", "--out", str(data), "--hours", "0.001",
                            "--no-progress"], cwd=REPO, capture_output=True, text=True, timeout=120)  # fmt: skip
    assert r.returncode == 2 and f"(pid {os.getpid()})" in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert list(data.iterdir()) == []

"""Property-based fuzzing of the CLI (issue 26, item 9): Hypothesis generates flag values for every
subcommand, suite and weather files, damaged run folders and damaged module agents, and each case
is checked against the invariants of README.md's Usage preamble:

* the exit status is one the README documents for that subcommand: 0; 1 only for ``evaluate``
  (failed episodes) and ``replay --check`` (a mismatch); 2 for bad input; 130 / 143 for signals;
* exit 2 prints exactly one line ``error: ...`` on stderr; exit 0 prints none;
* no ``Traceback`` on stderr or stdout;
* no file of the workspace that was there before changes (every file hashed before and after), and
  on exit 2 nothing is added (no file, no folder); on exit 0/1 files appear or change only under
  the command's own output (``--out``, ``--video``, ``--fcd``, ``--export-scene``, or the run
  folder that ``rescore`` writes its tables into), and the user's own files never change.

The generated cases call ``harness.cli.main`` in this process (cheap); ``test_a_sample_in_subprocesses``
runs a few through ``python -m harness.cli``. Every case runs in one tiny workspace built once
(``tests/faults/workspace.py``); what a case adds is removed after it. The runs are reproducible
(``derandomize=True``) and bounded: the module takes about a minute on two quiet cores. Values
the fuzzer must not generate, and why: a NUL byte (no real argv can hold one), a fresh ``--out``
for ``collect`` or ``--video`` / ``--export-scene`` (those would run for real, minutes),
``towns build`` of a real town (it rewrites the repository's town files). Cases found to be bugs
stay as ``@example``. The counts per class print at the end of the module.
"""

from __future__ import annotations

import collections
import gzip
import importlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from sumodrive.harness.cli import main
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.runs.agents import SHIPPED_POLICY
from tests.faults.workspace import REPO, build_tiny_workspace, tree

LONG = "n" * 300
COUNTS: collections.Counter = collections.Counter()  # class -> generated cases run
EXITS: collections.Counter = collections.Counter()  # (class, exit status) -> cases
HEALTH = [HealthCheck.function_scoped_fixture, HealthCheck.too_slow, HealthCheck.data_too_large,
          HealthCheck.filter_too_much]  # fmt: skip

#: The exit statuses each subcommand may end with (README.md, Usage).
SIGNALS = {130, 143}
ALLOWED = {cmd: {0, 2} | SIGNALS for cmd in ("towns", "suites", "render", "evaluate", "replay", "rescore", "report",
                                             "collect", "masks", "pretrain", "train", "train-masks", "attention",
                                             "study")}
ALLOWED["evaluate"] = ALLOWED["evaluate"] | {1}
ALLOWED["study"] = ALLOWED["study"] | {1}
USER_FILES = ("file.txt", "kept/summary.csv", "suite.yaml")  # never changed, whatever the exit status

# ------------------------------------------------------------------ hostile values
# Placeholders, filled per case: {W} the workspace, {run} its brake run, {data} its dataset, {suite}
# its suite file, {ep} the dataset's episode, {ckpt} the shipped checkpoint, {NEW} a path that does
# not exist yet (under the case's own folder), {LONG} a 300-character name.

NUMBERS = ["nan", "NaN", "inf", "-inf", "Infinity", "-1", "0", "-0", "1", "1e300", "-1e300", "1e-300", str(2**63),
           "9" * 400, "abc", "", " ", "\t", "ü", "∞", "½", "²", "0x10", "1e", "1,5", "--", "1 2",
           "\u200b1"]  # fmt: skip
#: collect's numbers: none that would collect anything new (``--hours 1`` is an hour of driving)
SAFE_NUMBERS = [n for n in NUMBERS if n not in ("1", "1e-300")]
PATHS = ["{W}/missing", "{W}/file.txt", "{W}/kept", "{W}/{LONG}", "", " ", "{W}/file.txt/x", "{run}", "{data}",
         "{suite}", "{run}/manifest.json", "{data}/manifest.json", "{run}/episodes.csv", "{W}/dir.yaml",
         "{W}/readonly", "ü", "{W}/missing/deeper", "/"]  # fmt: skip
OUTS = ["", " ", "{W}/file.txt", "{W}/kept", "{W}/{LONG}", "{W}/file.txt/sub", "{W}/readonly/sub", "{run}", "{data}",
        "{W}/dir.yaml", "{run}/steps", "{data}/episodes", "{NEW}", "{W}/{LONG}/x"]  # fmt: skip
FILES = ["", " ", "{W}/file.txt", "{W}/kept", "{W}/{LONG}.png", "{W}/file.txt/x.png", "{W}/readonly/x.png",
         "{W}/dir.yaml", "{W}/video.mp4", "{run}", "{NEW}.png", "{NEW}.jpg", "{NEW}"]  # fmt: skip
#: ``replay --video/--fcd``, ``render --export-scene``: only names that are refused (a valid one films a video)
VIDEO = ["", " ", "{W}/video.mp4", "{W}/{LONG}.mp4", "{W}/file.txt/v.mp4", "{W}/kept", "{W}/v", "{W}/f.csv",
         "{W}/{LONG}.xml", "{W}/file.txt/f.xml", "{W}/dir.yaml", "{W}/s.obj", "{W}/{LONG}.glb"]  # fmt: skip
LISTS = ["0,0", "", ",", " ", "-1", "0-", "-", "1-0", "a", "1e300", "0-99999999", str(2**40), "0,,0", "０", "0;1",
         "0 1", "nan", "0-0", " 0 ", "ü"]  # fmt: skip
NAMES = ["", ",", "Foggy", "ClearNoon,ClearNoon", "ClearNoon,", " ClearNoon ", "ü", LONG, "clearnoon",
         "ClearNoon;WetNoon", "town01,town01", "town99", ", ,"]  # fmt: skip
TEXT = ["", " ", "ü", "\u200b", LONG, "0:ClearNoon:0", "x:0", ":", "::", "0:ClearNoon:-1", "0:ClearNoon:" + "9" * 30,
        "{ep}:0", "{ep}:-1", "{ep}:99999", "{ep}:1e300", "{ep}:", "cuda", "cuda:99", "cpu", "auto", "town99",
        "ClearNoon", "%s", "{", "\\", "a\nb", "<script>", "'\"", "${HOME}", "lb9", "local", "nope:Agent",
        "harness:Nope", "leaderboard:{W}/file.txt", "leaderboard:", "a.b:1x", "0.0.0.0:0"]  # fmt: skip
JUNK = [["--bogus"], ["--bogus", "1"], ["extra"], ["-h"], ["--"], ["--no-progress", "--no-progress"]]


def _flag(pool):
    return st.sampled_from(pool)


#: Each subcommand: a cheap base command (valid: it resumes, or runs a tiny job into {NEW}) and the
#: flags the fuzzer rewrites, with their pools; "@i" is the positional argument at index i, a pool
#: of None a switch.
SPECS: dict[str, tuple[list[str], dict[str, list | None]]] = {
    "render": (["render", "--town", "town02", "--density", "empty", "--warmup", "0", "--out", "{NEW}", "--no-progress"],
               {"--town": TEXT + ["town01"], "--weather": TEXT + NAMES, "--seed": NUMBERS, "--density": TEXT + NAMES,
                "--warmup": NUMBERS, "--out": OUTS, "--export-scene": VIDEO, "--dump-scene": None}),
    "evaluate": (["evaluate", "--suite", "{suite}", "--agent", "brake", "--workers", "0", "--out", "{run}",
                  "--no-progress"],
                 {"--suite": PATHS + TEXT, "--agent": TEXT + PATHS, "--seeds": LISTS, "--routes": LISTS,
                  "--weathers": NAMES, "--workers": SAFE_NUMBERS, "--backend": TEXT, "--ray-address": TEXT,
                  "--scoring": TEXT, "--out": OUTS, "--device": TEXT, "--agent-timeout": NUMBERS}),
    "replay": (["replay", "{run}", "--episode", "0:ClearNoon:0", "--check", "--no-progress"],
               {"@1": PATHS, "--episode": TEXT, "--video": VIDEO, "--fcd": VIDEO, "--fps": NUMBERS,
                "--scale": NUMBERS, "--device": TEXT}),
    "rescore": (["rescore", "{run}", "--scoring", "lb2", "--no-progress"],
                {"@1": PATHS, "--scoring": TEXT + ["lb1", "lb21"]}),
    "report": (["report", "{run}", "--out", "{NEW}", "--no-progress"],
               {"@1": PATHS, "@+": PATHS, "--out": OUTS, "--labels": NAMES + TEXT, "--title": TEXT,
                "--force": None}),
    "collect": (["collect", "--out", "{data}", "--town", "town01", "--density", "empty", "--hours", "0.0005",
                 "--image-size", "32", "--max-episode-s", "2", "--no-progress"],
                {"--town": TEXT, "--density": TEXT, "--weathers": NAMES, "--hours": SAFE_NUMBERS,
                 "--out": [o for o in OUTS if o != "{NEW}"], "--seed": SAFE_NUMBERS,
                 "--noise-injection": SAFE_NUMBERS, "--workers": SAFE_NUMBERS, "--image-size": SAFE_NUMBERS,
                 "--max-episode-s": SAFE_NUMBERS, "--driver": PATHS + TEXT, "--beta": SAFE_NUMBERS,
                 "--round": SAFE_NUMBERS, "--segment-s": SAFE_NUMBERS, "--allow-test-weather": None}),
    "masks": (["masks", "{data}", "--frame", "{ep}:0", "--out", "{NEW}.png", "--step", "1", "--no-progress"],
              {"@1": PATHS, "--frame": TEXT, "--out": FILES, "--n-frames": NUMBERS, "--step": NUMBERS}),
    "pretrain": (["pretrain", "--data", "{data}", "--out", "{NEW}", "--epochs", "1", "--batch-size", "2",
                  "--frame-stride", "6", "--no-progress"],
                 {"--data": PATHS + ["{data},{data}", "{data},", "{data},{run}"], "--out": OUTS,
                  "--preset": TEXT, "--towns": NAMES, "--epochs": NUMBERS, "--lr": NUMBERS,
                  "--batch-size": NUMBERS, "--frame-stride": NUMBERS, "--standstill-keep": NUMBERS,
                  "--seed": NUMBERS, "--loader-workers": SAFE_NUMBERS, "--threads": NUMBERS}),
    "train": (["train", "--data", "{data}", "--out", "{NEW}", "--epochs", "1", "--batch-size", "2", "--frame-stride",
               "6", "--no-progress"],
              {"--data": PATHS, "--preset": TEXT, "--method": TEXT, "--att-weight": NUMBERS, "--hours": NUMBERS,
               "--weathers": NAMES, "--epochs": NUMBERS, "--batch-size": NUMBERS, "--frame-stride": NUMBERS,
               "--standstill-keep": NUMBERS, "--speed-weight": NUMBERS, "--aux-weight": NUMBERS, "--seed": NUMBERS,
               "--out": OUTS, "--backbone-weights": PATHS, "--mask-predictor": PATHS,
               "--loader-workers": SAFE_NUMBERS, "--threads": NUMBERS, "--device": TEXT, "--precision": TEXT}),
    "train-masks": (["train-masks", "--data", "{data}", "--out", "{NEW}", "--epochs", "1", "--width", "1",
                     "--no-progress"],
                    {"--data": PATHS, "--out": OUTS, "--preset": TEXT, "--epochs": NUMBERS, "--width": NUMBERS,
                     "--seed": NUMBERS}),
    "attention": (["attention", "{ckpt}", "--data", "{data}", "--frame", "{ep}:0", "--out", "{NEW}.png",
                   "--no-progress"],
                  {"@1": PATHS, "--data": PATHS, "--frame": TEXT, "--out": FILES}),
    # --plan: a valid case reads the spec and the cells' records, and runs nothing
    "study": (["study", "{W}/study.yaml", "--plan", "--no-progress"],
              {"@1": PATHS + ["{W}/study.yaml"], "--workers": SAFE_NUMBERS, "--backend": TEXT,
               "--ray-address": TEXT}),
}  # fmt: skip
#: a real town name would rebuild the repository's towns: only names that are none
TOWN_ARGS = st.one_of(
    st.just([]), st.just(["list"]), st.lists(st.sampled_from(TEXT + NAMES), min_size=1, max_size=2),
    st.tuples(st.just("build"), st.sampled_from([t for t in TEXT + NAMES if t not in ("town01", "town02", "town05")]))
    .map(list),
)  # fmt: skip


@st.composite
def _argv(draw, command: str) -> list[str]:
    """A subcommand's base command with one to three of its flags rewritten to hostile values."""
    if command == "towns":
        return ["towns", *draw(TOWN_ARGS)]
    if command == "suites":
        return ["suites", *draw(st.lists(st.sampled_from(JUNK + [[t] for t in TEXT]), max_size=2).map(sum_lists))]
    base, flags = SPECS[command]
    argv = list(base)
    for flag in draw(st.lists(st.sampled_from(sorted(flags)), min_size=1, max_size=3, unique=True)):
        pool = flags[flag]
        if pool is None:
            argv.append(flag)
        elif flag == "@+":
            argv.insert(2, draw(_flag(pool)))
        elif flag.startswith("@"):
            argv[int(flag[1:])] = draw(_flag(pool))
        elif flag in argv:
            argv[argv.index(flag) + 1] = draw(_flag(pool))
        else:
            argv += [flag, draw(_flag(pool))]
    return argv + draw(st.one_of(st.just([]), st.just([]), st.just([]), st.sampled_from(JUNK)))


def sum_lists(lists: list[list[str]]) -> list[str]:
    return [x for part in lists for x in part]


# ------------------------------------------------------------------ the workspace and the invariants


@pytest.fixture(scope="module")
def ws(tmp_path_factory, request) -> Path:
    w = tmp_path_factory.mktemp("fuzz")
    build_tiny_workspace(w)
    for folder in ("dir.yaml", "video.mp4", "readonly"):
        (w / folder).mkdir()
    _study_spec(w)
    (w / "readonly").chmod(0o555)
    yield w
    (w / "readonly").chmod(0o755)
    reporter = request.config.pluginmanager.get_plugin("terminalreporter")
    capture = request.config.pluginmanager.get_plugin("capturemanager")
    if reporter is not None and capture is not None and COUNTS:
        with capture.global_and_fixture_disabled():  # the summary of the module's cases, on the terminal
            reporter.write_line("")
            reporter.write_line(f"fuzzed cases per class ({sum(COUNTS.values())} in all):")
            for kind, n in sorted(COUNTS.items()):
                statuses = ", ".join(f"{k.rsplit(':', 1)[1]}: {v}" for k, v in sorted(EXITS.items())
                                     if k.rsplit(':', 1)[0] == kind)  # fmt: skip
                reporter.write_line(f"  {kind:<24} {n:>4}  (exit {statuses})")


def _study_spec(w: Path) -> None:
    """A valid study spec of the workspace: its dataset as the expert collection, its suite."""
    spec = yaml.safe_load((REPO / "tests" / "harness" / "study" / "tiny_study.yaml").read_text())
    spec.update(out=str(w / "study"), cells=str(w / "cells"))
    spec["expert"].update(data=str(w / "data"), density="empty", seed=0, hours=0.0005, image_size=32,
                          max_episode_s=2.0)
    spec["grid"]["hours"] = [0.0005]
    spec["recipes"]["tiny"]["rounds"] = []
    spec["evaluate"]["suites"] = [{"name": "one", "suite": str(w / "suite.yaml")}]
    (w / "study.yaml").write_text(yaml.safe_dump(spec))


def _episode(w: Path) -> str:
    return next((w / "data" / "episodes").iterdir()).name


def _fill(arg: str, w: Path, new: Path) -> str:
    for key, value in (("{NEW}", new), ("{W}", w), ("{run}", w / "run"), ("{data}", w / "data"),
                       ("{suite}", w / "suite.yaml"), ("{ep}", _episode(w)), ("{ckpt}", SHIPPED_POLICY),
                       ("{LONG}", LONG)):  # fmt: skip
        arg = arg.replace(key, str(value))
    return arg


def _folders(w: Path) -> set[str]:
    return {str(p.relative_to(w)) for p in w.rglob("*") if p.is_dir()}


def _targets(argv: list[str], w: Path) -> list[Path]:
    """What the command may write on success: the last value of each output flag, and for
    ``rescore`` its run folder."""
    out = []
    for flag in ("--out", "--video", "--fcd", "--export-scene"):
        values = [argv[i + 1] for i, a in enumerate(argv[:-1]) if a == flag]
        if values and values[-1].strip():
            out.append((w / values[-1]).resolve())
    if argv and argv[0] == "rescore" and len(argv) > 1:
        out.append((w / argv[1]).resolve())
    # a command that reads a dataset may build its training cache there (README: "a pre-decoded
    # memory-mapped cache built once per dataset and resolution")
    datasets = [argv[i + 1] for i, a in enumerate(argv[:-1]) if a == "--data"]
    if argv and argv[0] == "masks" and len(argv) > 1:
        datasets.append(argv[1])
    for value in datasets:
        out += [(w / d.strip() / "cache").resolve() for d in value.split(",") if d.strip()]
    return out


def _under(path: Path, targets: list[Path]) -> bool:
    path = path.resolve()
    return any(path == t or t in path.parents for t in targets)


class Case:
    """One generated case: the workspace's state before, the command, the checks after, the clean-up."""

    def __init__(self, w: Path, kind: str):
        self.w, self.kind = w, kind
        self.own = w / "cases"
        shutil.rmtree(self.own, ignore_errors=True)
        self.own.mkdir()
        self.new = self.own / "new"

    def fill(self, argv: list[str]) -> list[str]:
        return [_fill(a, self.w, self.new) for a in argv]

    def snapshot(self) -> None:
        self.files, self.dirs = tree(self.w), _folders(self.w)

    def check(self, argv: list[str], rc: int, out: str, err: str, allowed: set[int]) -> None:
        w = self.w
        COUNTS[self.kind] += 1
        EXITS[f"{self.kind}:{rc}"] += 1
        shown = f"sumodrive {' '.join(map(repr, argv))}\nexit {rc}\nstdout: {out[-1500:]}\nstderr: {err[-2500:]}"
        assert rc in allowed, shown
        assert "Traceback" not in err and "Traceback" not in out, shown
        errors = [ln for ln in err.splitlines() if ln.startswith("error:")]
        if rc == 2:
            assert len(errors) == 1 and len(errors[0]) > len("error: "), shown
        if rc == 0:
            assert not errors, shown
        after, dirs = tree(w), _folders(w)
        changed = sorted(k for k in self.files if after.get(k) != self.files[k])  # changed or removed
        added = sorted(set(after) - set(self.files)) + sorted(dirs - self.dirs)
        assert not [f for f in USER_FILES if f in changed], f"a user's file changed: {changed}\n{shown}"
        if rc in (0, 1):
            targets = _targets(argv, w)
            outside = [p for p in changed + added if not _under(w / p, targets)]
            assert not outside, f"files changed or added outside the command's output {targets}: {outside}\n{shown}"
        else:
            assert not changed and not added, f"changed {changed}, added {added}\n{shown}"

    def clean(self) -> None:
        """Remove what the case added (so that every case sees the same workspace)."""
        for rel in sorted(set(tree(self.w)) - set(self.files)):
            (self.w / rel).unlink(missing_ok=True)
        for rel in sorted(_folders(self.w) - self.dirs, key=len, reverse=True):
            shutil.rmtree(self.w / rel, ignore_errors=True)
        shutil.rmtree(self.own, ignore_errors=True)


def _run(case: Case, argv: list[str], capfd, allowed: set[int]) -> tuple[int, str]:
    """``main(argv)`` in this process, checked; (exit status, stderr)."""
    capfd.readouterr()
    try:
        rc = main(argv)
        out, err = capfd.readouterr()
        case.check(argv, rc, out, err, allowed)
        return rc, err
    finally:
        case.clean()


@pytest.fixture
def in_ws(ws, monkeypatch):
    monkeypatch.chdir(ws)  # relative paths (and any default output) land in the workspace
    return ws


def _allowed(argv: list[str]) -> set[int]:
    allowed = set(ALLOWED[argv[0]]) if argv and argv[0] in ALLOWED else {0, 2}
    if argv and argv[0] == "replay" and "--check" in argv:
        allowed.add(1)
    return allowed


# ------------------------------------------------------------------ class 1: generated flag values

CHEAP = ("towns", "suites", "evaluate", "replay", "rescore", "report", "masks", "attention", "render", "collect",
         "study")
COSTLY = ("pretrain", "train", "train-masks")  # a valid case trains (seconds): fewer examples


def _fuzz_flags(command: str, data, in_ws, capfd) -> None:
    argv = data.draw(_argv(command), label="argv")
    case = Case(in_ws, f"flags:{command}")
    argv = case.fill(argv)
    case.snapshot()
    _run(case, argv, capfd, _allowed(argv))


@pytest.mark.parametrize("command", CHEAP)
@settings(max_examples=30, deadline=None, derandomize=True, suppress_health_check=HEALTH, database=None)
@given(data=st.data())
def test_generated_flags(command, data, in_ws, capfd):
    _fuzz_flags(command, data, in_ws, capfd)


@pytest.mark.parametrize("command", COSTLY)
@settings(max_examples=16, deadline=None, derandomize=True, suppress_health_check=HEALTH, database=None)
@given(data=st.data())
def test_generated_flags_of_training(command, data, in_ws, capfd):
    _fuzz_flags(command, data, in_ws, capfd)


@pytest.mark.parametrize("argv", [
    ["towns", "build", ""],  # was: every town rebuilt in the repository
    ["render", "--town", "town02", "--density", "", "--out", "{NEW}"],  # was: --out made, then refused
    ["attention", "{ckpt}", "--data", "{data}", "--frame", "{ep}:0", "--out", "{W}/file.txt"],  # was: overwritten
])  # fmt: skip
def test_found_flag_cases(argv, in_ws, capfd):
    """Cases the fuzzer found, kept as they were refused once fixed."""
    case = Case(in_ws, "flags:found")
    argv = case.fill(argv)
    case.snapshot()
    assert _run(case, argv, capfd, _allowed(argv))[0] == 2


def test_every_subcommand_is_fuzzed():
    """The fuzzed subcommands are exactly those of ``sumodrive --help``."""
    from sumodrive.harness.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    assert set(sub.choices) == set(CHEAP) | set(COSTLY) == set(ALLOWED)


# ------------------------------------------------------------------ class 2: generated suite files

VALUES = [None, "", "x", -1, 0, 1, 1e300, float("nan"), float("inf"), -float("inf"), True, [], {}, [None], 2**70,
          "ClearNoon", ["ClearNoon", "ClearNoon"], [0, 0], -0.5, "town99", "0", [1, 2], {"lane": "x"}, "ü" * 3, LONG,
          [{"type": "control_loss", "trigger_m": 10.0}], [{"type": "nope", "trigger_m": -1}],
          [{"type": "control_loss", "trigger_m": 50.0}, {"type": "turn_cyclist", "trigger_m": 5.0}],
          [{"type": "red_light_runner", "trigger_m": 1e9, "side": "up"}], {"pos_m": 1e300, "lane": ""}]  # fmt: skip
SUITE_PLACES = ["protocol", "town", "density", "weathers", "seeds", "timeout", "routes", "description", "weathers.0",
                "seeds.0", "routes.0", "routes.0.start", "routes.0.goal", "routes.0.start.lane", "routes.0.start.pos_m",
                "routes.0.goal.lane", "routes.0.goal.pos_m", "routes.0.scenarios", "routes.0.length_m",
                "routes.0.turns"]  # fmt: skip
TEXT_EDITS = ["dup-key", "cut", "bad-byte", "tab", "alias-loop", "python-tag", "bom", "crlf", "anchors", "not-yaml",
              "empty", "a-list"]  # fmt: skip


def _walk(doc, place: str):
    """(parent, key) of a dotted ``place`` in ``doc``, or None where it does not exist."""
    *path, last = place.split(".")
    node = doc
    for part in path:
        key = int(part) if part.isdigit() else part
        try:
            node = node[key]
        except (KeyError, IndexError, TypeError):
            return None
    key = int(last) if last.isdigit() else last
    if isinstance(node, dict) or (isinstance(node, list) and isinstance(key, int) and key < len(node)):
        return node, key
    return None


def _edit(doc, op) -> None:
    kind, place, value = op
    found = _walk(doc, place)
    if found is None:
        return
    parent, key = found
    if kind == "del" and (isinstance(parent, list) or key in parent):
        del parent[key]
    elif kind == "set":
        parent[key] = value
    elif kind == "unknown" and isinstance(parent.get(key) if isinstance(parent, dict) else parent[key], dict):
        (parent[key])[str(value)[:20] or "extra"] = 1
    elif kind == "dup" and isinstance(parent.get(key) if isinstance(parent, dict) else None, list) and parent[key]:
        parent[key].append(parent[key][0])


def _text_edit(text: str, edit: str, at: int) -> bytes:
    at = at % (len(text) + 1)
    first_key = text.split(":", 1)[0].strip() or "town"
    return {
        "dup-key": (text + f"{first_key}: again\n"), "cut": text[:at], "tab": text.replace("  ", "\t", 1),
        "alias-loop": text + "loop: &a [*a]\n", "python-tag": text + "x: !!python/object/apply:os.system ['true']\n",
        "bom": "\ufeff" + text, "crlf": text.replace("\n", "\r\n"), "not-yaml": text[:at] + "]: [{\n" + text[at:],
        "anchors": "a: &a [1, 2]\nb: &b [*a, *a, *a]\nc: [*b, *b, *b]\n" + text, "empty": "", "a-list": "- 1\n- 2\n",
    }.get(edit, text).encode() if edit != "bad-byte" else text[:at].encode() + b"\xff\xfe" + text[at:].encode()


def _doc_edits(places):
    return st.lists(st.tuples(st.sampled_from(["del", "set", "set", "unknown", "dup"]), st.sampled_from(places),
                              st.sampled_from(VALUES)), min_size=1, max_size=3)  # fmt: skip


@settings(max_examples=60, deadline=None, derandomize=True, suppress_health_check=HEALTH, database=None)
@given(edits=_doc_edits(SUITE_PLACES), text=st.one_of(st.none(), st.sampled_from(TEXT_EDITS)),
       at=st.integers(0, 10_000))  # fmt: skip
@example(edits=[("set", "routes.0.goal.pos_m", 1e300)], text=None, at=0)
@example(edits=[("set", "seeds", [2**70])], text=None, at=0)
def test_generated_suite_files(edits, text, at, in_ws, capfd):
    """``evaluate --suite FILE`` of a mutated suite into a copy of the workspace's run (valid or
    not, the mutated file is another suite: refused there, after every check of the file; a
    mutation that leaves the bytes as they were resumes it)."""
    import copy

    case = Case(in_ws, "suite files")
    doc = copy.deepcopy(yaml.safe_load((in_ws / "suite.yaml").read_text()))
    for op in edits:
        _edit(doc, op)
    body = yaml.safe_dump(doc, allow_unicode=True)
    path = case.own / "mutated.yaml"
    path.write_bytes(_text_edit(body, text, at) if text else body.encode())
    shutil.copytree(in_ws / "run", case.own / "run")  # a resume would record the file's path in the shared run
    argv = ["evaluate", "--suite", str(path), "--agent", "brake", "--workers", "0", "--out", str(case.own / "run"),
            "--no-progress"]  # fmt: skip
    case.snapshot()
    _run(case, argv, capfd, {0, 2})


# ------------------------------------------------------------------ class 3: generated weather files

WEATHER_FIELDS = ["split", "sun_elevation_deg", "sun_azimuth_deg", "sun_color", "sun_intensity", "ambient",
                  "sky_zenith", "sky_horizon", "cloudiness", "fog_density", "fog_color", "rain_intensity", "wetness",
                  "sun_color.0", "fog_color.2"]  # fmt: skip
WEATHER_VALUES = VALUES + [255, 256, [0, 0, 0], [0, 0], [0, 0, 0, 0], [1.5, 0, 0], -90, 91, 360.5, "training", "new",
                           "test", [True, 0, 0], 1e-320]  # fmt: skip


@settings(max_examples=100, deadline=None, derandomize=True, suppress_health_check=HEALTH, database=None)
@given(preset=st.sampled_from(["ClearNoon", "WetSunset", "HardRainSunset"]),
       edits=st.lists(st.tuples(st.sampled_from(["del", "set", "set", "unknown"]), st.sampled_from(WEATHER_FIELDS),
                                st.sampled_from(WEATHER_VALUES)), max_size=3),
       rename=st.sampled_from([None, None, None, "", 1, "ClearSunset", "a b", "a,b", " x", LONG, True, 1.5]),
       top=st.sampled_from([None, None, None, "list", "null", "text"]),
       text=st.one_of(st.none(), st.sampled_from(TEXT_EDITS)), at=st.integers(0, 100_000))  # fmt: skip
@example(preset="ClearNoon", edits=[], rename=1, top=None, text=None, at=0)  # was: a weather named 1 loaded
@example(preset="ClearNoon", edits=[], rename="a,b", top=None, text=None, at=0)  # was: a name --weathers cannot give
def test_generated_weather_files(preset, edits, rename, top, text, at, tmp_path):
    """``load_weathers(path)`` of a mutated ``weathers.yaml``: it loads, every name a string and
    every preset a ``Weather``, or it raises one line of ``SumodriveError`` naming the file."""
    from sumodrive.harness.core.config import Weather, load_weathers
    from sumodrive.sumo_scenarios import WEATHERS_FILE

    COUNTS["weather files"] += 1
    doc = yaml.safe_load(WEATHERS_FILE.read_text())
    sub = {preset: doc[preset]}
    for kind, place, value in edits:
        _edit(sub, (kind, f"{preset}.{place}", value))
    if rename is not None:
        doc[rename] = doc.pop(preset)
    if top is not None:
        doc = {"list": list(doc.values()), "null": None, "text": "weathers"}[top]
    body = yaml.safe_dump(doc, allow_unicode=True)
    path = tmp_path / f"weathers_{COUNTS['weather files']}.yaml"  # load_weathers caches by path
    path.write_bytes(_text_edit(body, text, at) if text else body.encode())
    try:
        weathers = load_weathers(path)
    except SumodriveError as exc:
        EXITS["weather files:refused"] += 1
        message = str(exc)
        assert "\n" not in message and str(path) in message, message
        return
    EXITS["weather files:loaded"] += 1
    assert weathers and all(isinstance(k, str) and isinstance(v, Weather) and v.name == k
                            for k, v in weathers.items()), weathers  # fmt: skip


# ------------------------------------------------------------------ class 4: damaged run folders

MANIFEST_PLACES = ["manifest_version", "suite", "suite.name", "suite.path", "suite.sha256", "suite.town", "agent",
                   "agent.kind", "agent.spec", "agent.name", "scoring", "seeds", "seeds.0", "routes", "routes.0",
                   "weathers", "weathers.0", "n_planned", "workers", "device", "devices", "command", "detection",
                   "detection.profile", "detection.goal_radius_m", "versions", "git", "created_unix_s",
                   "agent_timeout_s", "agent_timeouts", "resumed_by"]  # fmt: skip
RECORD_PLACES = ["row", "events", "events.0", "events.0.time_s", "events.0.type", "row.route_id", "row.weather",
                 "row.seed", "row.status", "row.success", "row.route_completion", "row.driving_score", "row.steps",
                 "row.trajectory_sha256", "row.collisions_vehicle", "row.error", "row.scoring", "row.agent",
                 "row.route_length_m", "row.suite"]  # fmt: skip
TABLES = ["episodes.csv", "infractions.csv", "summary.csv", "per_seed.csv", "simulation_results.json"]
DAMAGE = st.one_of(
    st.tuples(st.just("manifest"), _doc_edits(MANIFEST_PLACES)),
    st.tuples(st.just("record"), _doc_edits(RECORD_PLACES)),
    st.tuples(st.sampled_from(["cut", "garble", "remove"]),
              st.sampled_from(["manifest.json", "episodes/0_ClearNoon_0.json", "steps/0_ClearNoon_0.csv.gz", *TABLES]),
              st.integers(0, 5000)),
    st.tuples(st.just("step rows"), st.integers(0, 1600)),
)  # fmt: skip
RUN_COMMANDS = {
    "replay": ["replay", "{dmg}", "--episode", "0:ClearNoon:0", "--check", "--no-progress"],
    "rescore": ["rescore", "{dmg}", "--scoring", "lb21", "--no-progress"],
    "report": ["report", "{dmg}", "--out", "{NEW}", "--no-progress"],
    "evaluate": ["evaluate", "--suite", "{suite}", "--agent", "brake", "--workers", "0", "--out", "{dmg}",
                 "--no-progress"],
}  # fmt: skip


def _damage(run: Path, damage) -> None:
    kind = damage[0]
    if kind in ("manifest", "record"):
        path = run / ("manifest.json" if kind == "manifest" else "episodes/0_ClearNoon_0.json")
        doc = json.loads(path.read_text())
        for op in damage[1]:
            _edit(doc, op)
        path.write_text(json.dumps(doc))  # NaN and Infinity as Python's json writes them
    elif kind == "step rows":  # a valid gzip that holds the first n rows
        path = run / "steps" / "0_ClearNoon_0.csv.gz"
        lines = gzip.decompress(path.read_bytes()).decode().splitlines(keepends=True)
        path.write_bytes(gzip.compress("".join(lines[: damage[1] + 1]).encode(), mtime=0))
    else:
        _, name, at = damage
        path = run / name
        data = path.read_bytes()
        if kind == "remove":
            path.unlink()
        elif kind == "cut":
            path.write_bytes(data[: at % (len(data) + 1)])
        else:
            at %= max(len(data), 1)
            path.write_bytes(data[:at] + bytes([data[at] ^ 0x5A]) + data[at + 1 :] if data else b"\x00")


@settings(max_examples=50, deadline=None, derandomize=True, suppress_health_check=HEALTH, database=None)
@given(damages=st.lists(DAMAGE, min_size=1, max_size=2), command=st.sampled_from(sorted(RUN_COMMANDS)))
@example(damages=[("manifest", [("set", "seeds", [2**70])])], command="evaluate")
@example(damages=[("step rows", 100)], command="replay")  # a valid step log cut short: a mismatch, exit 1
@example(damages=[("remove", "steps/0_ClearNoon_0.csv.gz", 0)], command="replay")  # compared by its sha256: 0
def test_damaged_run_folders(damages, command, in_ws, capfd):
    """A copy of the workspace's run, damaged, read by ``replay --check``, ``rescore``, ``report``
    and a resumed ``evaluate``."""
    case = Case(in_ws, f"damaged runs:{command}")
    dmg = case.own / "run"
    shutil.copytree(in_ws / "run", dmg)
    for damage in damages:
        _damage(dmg, damage)
    argv = [a.replace("{dmg}", str(dmg)) for a in case.fill(RUN_COMMANDS[command])]
    case.snapshot()
    _run(case, argv, capfd, _allowed(argv))


# ------------------------------------------------------------------ class 5: damaged module agents

AGENT = '''\
import sys
import time

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import Control, Sensors


class BadStr(Exception):
    def __str__(self):
        raise RuntimeError("str() of this exception raises")


class Boom(BaseException):
    pass


{at_import}


class Agent:
    def __init__(self):
        {at_init}

    def sensors(self):
        {at_sensors}
        return Sensors(cameras=(), modalities=frozenset(), privileged=False)

    def reset(self, info):
        {at_reset}

    def act(self, obs):
        {at_act}
        return Control(steer=0.0, throttle=0.0, brake=1.0)

    def close(self):
        {at_close}
'''
STAGES = ("import", "init", "sensors", "reset", "act", "close")
EXCEPTIONS = ["ValueError", "RuntimeError", "KeyError", "TypeError", "ZeroDivisionError", "OSError", "MemoryError",
              "RecursionError", "AssertionError", "StopIteration", "NotImplementedError", "ImportError",
              "ModuleNotFoundError", "SumodriveError", "BadStr", "Boom", "KeyboardInterrupt", "GeneratorExit"]
MESSAGES = ["boom", "", "a\nb", LONG, "ü", "%s {}", "error: not mine"]
WRONG = {"sensors": ["None", "'cameras'", "Sensors"], "act": ["None", "1", "Control(steer=float('nan'), throttle=0.0, "
         "brake=1.0)", "Control(steer='x', throttle=0.0, brake=1.0)", "(0.0, 0.0, 1.0)"]}  # fmt: skip
FAULT = st.one_of(
    st.tuples(st.just("raise"), st.sampled_from(STAGES), st.sampled_from(EXCEPTIONS), st.sampled_from(MESSAGES)),
    st.tuples(st.just("exit"), st.sampled_from(STAGES), st.sampled_from(["0", "1", "2", "None", "'bye'", "130"]),
              st.just("")),
    st.sampled_from(["sensors", "act"]).flatmap(
        lambda stage: st.tuples(st.just("return"), st.just(stage), st.sampled_from(WRONG[stage]), st.just(""))),
    st.tuples(st.just("hang"), st.sampled_from(["reset", "act"]), st.just("2.0"), st.just("")),
)  # fmt: skip


def _agent_source(fault) -> str:
    how, stage, what, message = fault
    code = {"raise": f"raise {what}({message!r})", "exit": f"sys.exit({what})", "return": f"return {what}",
            "hang": f"time.sleep({what})"}[how]  # fmt: skip
    bodies = {f"at_{s}": (code if s == stage else "pass") for s in STAGES}
    if stage == "import":
        bodies["at_import"] = code
    else:
        bodies["at_import"] = ""
    return AGENT.format(**bodies)


def _expected(fault) -> set[int]:
    how, stage, what, _ = fault
    if how == "raise" and what == "KeyboardInterrupt":
        return {130}  # Ctrl-C, whoever raises it
    return {2} if stage in ("import", "init", "sensors") else {1}  # not built: one error line; built: failed episode


@settings(max_examples=20, deadline=None, derandomize=True, suppress_health_check=HEALTH, database=None)
@given(fault=FAULT)
@example(fault=("raise", "import", "GeneratorExit", "boom"))  # was: a traceback (a BaseException, not caught)
@example(fault=("raise", "init", "Boom", ""))  # was: a traceback (the agent's own BaseException)
@example(fault=("raise", "act", "Boom", "boom"))  # was: a traceback out of the episode
@example(fault=("raise", "init", "BadStr", ""))  # was: a traceback (str() of what it raised raises)
@example(fault=("raise", "act", "BadStr", ""))
def test_damaged_agents(fault, in_ws, capfd, monkeypatch):
    """``evaluate --agent module:Agent --workers 0`` of an agent whose import, constructor,
    ``sensors``, ``reset``, ``act`` or ``close`` raises, exits or hangs: not built, one error line
    (exit 2); built, its episode is ``Failed - Agent ...`` (exit 1)."""
    case = Case(in_ws, "damaged agents")
    name = f"fuzz_agent_{COUNTS['damaged agents']}"
    (case.own / f"{name}.py").write_text(_agent_source(fault))
    monkeypatch.syspath_prepend(str(case.own))
    monkeypatch.setattr(sys, "dont_write_bytecode", True)
    importlib.invalidate_caches()
    argv = ["evaluate", "--suite", str(in_ws / "suite.yaml"), "--agent", f"{name}:Agent", "--workers", "0", "--out",
            str(case.own / "agentrun"), "--agent-timeout", "0.5", "--no-progress"]  # fmt: skip
    case.snapshot()
    try:
        rc, err = _run(case, argv, capfd, _expected(fault))
    finally:
        sys.modules.pop(name, None)
    if rc == 1:  # the agent's failure, named as the agent's (not the simulation's)
        assert "(Failed - Agent " in err.splitlines()[-1], err[-1500:]


# ------------------------------------------------------------------ a sample, through subprocesses

SUBPROCESS_COMMANDS = ("towns", "suites", "evaluate", "replay", "rescore", "report", "masks", "render")


def _cli(argv: list[str], cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(REPO), "PYTHONDONTWRITEBYTECODE": "1"}
    return subprocess.run([sys.executable, "-m", "sumodrive", *argv], cwd=cwd, env=env, capture_output=True,
                          encoding="utf-8", errors="backslashreplace", timeout=300)  # fmt: skip


@settings(max_examples=8, deadline=None, derandomize=True, suppress_health_check=HEALTH, database=None)
@given(argv=st.sampled_from(SUBPROCESS_COMMANDS).flatmap(_argv))
@example(argv=["report", "{run}", "--out", "{NEW}", "--title", "\udcff", "--no-progress"])  # was: a traceback
@example(argv=["evaluate", "--suite", "{W}/\udcff.yaml", "--agent", "brake", "--workers", "0", "--out", "{run}"])
@example(argv=["rescore", "{W}/\udcff", "--scoring", "lb2"])
@example(argv=["report", "{run}", "--out", "{W}/cases/\udcff", "--no-progress"])  # its path printed on stdout
def test_a_sample_in_subprocesses(argv, ws):
    """A few generated cases as a user runs them: ``python -m harness.cli`` in the workspace (the
    real stdout and stderr, their encodings, the process's exit status)."""
    case = Case(ws, f"subprocess:{argv[0]}")
    argv = case.fill(argv)
    case.snapshot()
    try:
        r = _cli(argv, ws)
        case.check(argv, r.returncode, r.stdout, r.stderr, _allowed(argv))
    finally:
        case.clean()

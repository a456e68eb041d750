"""The console command: tables, help, and one-line errors with exit status 2."""

import re
import subprocess
import sys

from sumodrive.harness.core.config import load_suite, suite_names


def run(*args):
    return subprocess.run([sys.executable, "-m", "sumodrive", *args], capture_output=True, text=True)


def columns(table: str) -> list[dict[str, str]]:
    """The rows of a printed table as {header: cell}, cut where the dashes under the header are."""
    header, rule, *rows = table.splitlines()
    spans = [(m.start(), m.end()) for m in re.finditer(r"-+", rule)]
    names = [header[a:b].strip() for a, b in spans]
    return [{n: row[a:b].strip() for n, (a, b) in zip(names, spans, strict=True)} for row in rows]


def test_towns_and_suites_tables():
    t = run("towns")
    assert t.returncode == 0
    towns = columns(t.stdout)
    assert [r["town"] for r in towns] == ["town01", "town02", "town05"]
    assert towns[2]["lanes"] == "2-3" and towns[0]["size"].endswith(" m")
    s = run("suites")
    assert s.returncode == 0
    suites = {r["suite"]: r for r in columns(s.stdout)}
    assert set(suites) == set(suite_names())
    quick = load_suite("quickstart")
    assert suites["quickstart"] == {"suite": "quickstart", "town": quick.town, "protocol": quick.protocol,
                                    "routes": str(len(quick.routes)), "density": quick.density,
                                    "weathers": ",".join(quick.weathers)}  # fmt: skip


def test_help_everywhere():
    for cmd in ([], ["towns"], ["suites"], ["render"], ["evaluate"], ["replay"], ["train"], ["report"]):
        r = run(*cmd, "--help")
        assert r.returncode == 0 and "usage" in r.stdout


def test_unknown_names_give_one_line_errors():
    for args, words in (
        (["towns", "build", "town99"], "valid towns"),
        (["render", "--town", "town99"], "valid towns"),
        (["render", "--weather", "Fog"], "valid weathers"),
        (["evaluate", "--suite", "nope"], "valid suites"),
        (["evaluate", "--seeds", "a,b"], "--seeds"),
        (["evaluate", "--device", "gpu"], "--device must be cpu, cuda, cuda:N or auto"),
        (["train", "--data", "nowhere", "--device", "tpu"], "--device must be"),
        (["report", "no/such/run", "--out", "no/such/report"], "run folder no/such/run does not exist"),
    ):
        r = run(*args)
        assert r.returncode == 2, (args, r.stderr)
        err = r.stderr.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("error:") and words in err[0], r.stderr
        assert "Traceback" not in r.stderr


def test_device_cuda_without_cuda_is_one_line_naming_the_fix():
    import pytest
    import torch

    if torch.cuda.is_available():
        pytest.skip("needs a machine without CUDA")
    r = run("evaluate", "--device", "cuda")  # the default agent, the shipped policy
    assert r.returncode == 2 and "Traceback" not in r.stderr
    err = r.stderr.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: --device cuda: CUDA is not available")
    assert "--device cpu" in err[0]


def test_seed_and_route_lists_are_parsed_strictly():
    from sumodrive.harness.cli import MAX_LIST, int_list

    assert int_list("0-2,5", "--seeds") == [0, 1, 2, 5] and int_list(" 7 ", "--seeds") == [7]
    for text, words in (("0,,1", "must be non-negative integers"), ("-1", "must be non-negative"),
                        ("0-1000000000", f"more than {MAX_LIST:,}"), ("3-1", "runs backwards"),
                        ("0,1,1", "twice"), ("1.5", "must be")):  # fmt: skip
        r = run("evaluate", "--suite", "quickstart", "--agent", "brake", "--seeds", text)
        err = r.stderr.strip().splitlines()
        assert r.returncode == 2 and len(err) == 1 and words in err[0] and "Traceback" not in r.stderr, (text, err)


def test_negative_seeds_and_step_counts_are_refused_by_the_parser():
    for args in (["render", "--seed", "-1"], ["render", "--warmup", "-5"], ["collect", "--seed", "x"],
                 ["train", "--data", "d", "--seed", "-2"]):  # fmt: skip
        r = run(*args)
        flag = args[-2]
        assert r.returncode == 2 and r.stderr.count("error:") == 1, (args, r.stderr)
        assert f"argument {flag}: must be a non-negative integer" in r.stderr and "Traceback" not in r.stderr

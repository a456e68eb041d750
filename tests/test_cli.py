"""The console command: tables, help, and one-line errors with exit status 2."""

import subprocess
import sys


def run(*args):
    return subprocess.run([sys.executable, "-m", "harness.cli", *args], capture_output=True, text=True)


def test_towns_and_suites_tables():
    t = run("towns")
    assert t.returncode == 0
    lines = t.stdout.splitlines()
    assert lines[0].split()[:3] == ["town", "size", "junctions"] and len(lines) == 4
    s = run("suites")
    assert s.returncode == 0 and "nocrash-town02-busy-newweather" in s.stdout and "quickstart" in s.stdout


def test_help_everywhere():
    for cmd in ([], ["towns"], ["suites"], ["render"], ["evaluate"]):
        r = run(*cmd, "--help")
        assert r.returncode == 0 and "usage" in r.stdout


def test_unknown_names_give_one_line_errors():
    for args, words in (
        (["towns", "build", "town99"], "valid towns"),
        (["render", "--town", "town99"], "valid towns"),
        (["render", "--weather", "Fog"], "valid weathers"),
        (["evaluate", "--suite", "nope"], "valid suites"),
        (["evaluate", "--seeds", "a,b"], "--seeds"),
    ):
        r = run(*args)
        assert r.returncode == 2, (args, r.stderr)
        err = r.stderr.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("error:") and words in err[0], r.stderr
        assert "Traceback" not in r.stderr

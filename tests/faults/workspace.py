"""What the fault suite's modules share: the tiny workspace (a one-route suite, a brake run, an
18-frame dataset, a user's folder), built through the CLI itself, and the workspace's hashes."""

from __future__ import annotations

import hashlib
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]


def tree(folder: Path) -> dict[str, str]:
    """Every file under ``folder`` (relative name -> sha256 of its bytes)."""
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}  # fmt: skip


def build_tiny_workspace(w: Path) -> dict:
    """Write into ``w``: ``suite.yaml`` (quickstart's first route, ClearNoon, seed 0), ``run/`` (its
    brake run, one episode), ``data/`` (an 18-frame town01 dataset of 32 px images), ``file.txt``
    and ``kept/`` (a user's file and folder); returns the suite as the dict written."""
    from sumodrive.harness.cli import main

    raw = yaml.safe_load((REPO / "sumo_scenarios" / "suites" / "quickstart.yaml").read_text())
    raw["routes"] = raw["routes"][:1]
    raw["weathers"], raw["seeds"] = ["ClearNoon"], [0]
    (w / "suite.yaml").write_text(yaml.safe_dump(raw))
    assert main(["evaluate", "--suite", str(w / "suite.yaml"), "--agent", "brake", "--out", str(w / "run"),
                 "--workers", "0", "--no-progress"]) == 0  # fmt: skip
    assert main(["collect", "--out", str(w / "data"), "--density", "empty", "--hours", "0.0005", "--image-size",
                 "32", "--max-episode-s", "2", "--no-progress"]) == 0  # fmt: skip
    (w / "file.txt").write_text("a user's file\n")
    (w / "kept").mkdir()
    (w / "kept" / "summary.csv").write_text("a table the user keeps\n")
    return raw

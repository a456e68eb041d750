"""Which code made a result: the git commit of the checkout and the installed package versions.

One place for what run folders (``manifest.json``), datasets (``episode.json``) and checkpoints
record about the code that wrote them.
"""

from __future__ import annotations

import subprocess
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

#: The checkout holding the installed packages (an editable install) or the site-packages folder.
REPO_ROOT = Path(__file__).resolve().parents[2]
#: The folders whose changes make a commit "dirty" for datasets (code that shapes the frames).
DATA_CODE_PATHS = ("harness", "render", "sumo_scenarios")


def _git(*args: str) -> subprocess.CompletedProcess | None:
    try:
        return subprocess.run(["git", *args], cwd=REPO_ROOT, capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None


def head_commit() -> str | None:
    """The HEAD commit of the checkout, or None outside git."""
    out = _git("rev-parse", "HEAD")
    return out.stdout.strip() or None if out is not None and out.returncode == 0 else None


def git_state() -> dict:
    """``{"commit": HEAD or None, "dirty": tracked files differ from HEAD (None outside git)}``."""
    commit = head_commit()
    if commit is None:
        return {"commit": None, "dirty": None}
    status = _git("status", "--porcelain", "--untracked-files=no")
    return {"commit": commit, "dirty": None if status is None else bool(status.stdout.strip())}


def git_commit_label(paths: tuple[str, ...] = DATA_CODE_PATHS) -> str | None:
    """HEAD, with ``+dirty`` when tracked files under ``paths`` differ from it; None outside git."""
    commit = head_commit()
    if commit is None:
        return None
    diff = _git("diff", "--quiet", "HEAD", "--", *paths)
    return commit + ("+dirty" if diff is not None and diff.returncode == 1 else "")


def package_version(dist: str) -> str | None:
    """The installed version of distribution ``dist``, or None."""
    try:
        return version(dist)
    except PackageNotFoundError:
        return None


def sumodrive_version() -> str:
    return package_version("sumodrive") or "unknown"

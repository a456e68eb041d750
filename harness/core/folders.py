"""Output folders: what a folder holds, and making one ready for a command's output.

Every command that writes a folder (``evaluate``'s run folder, ``collect``'s dataset, ``render``'s
images) goes through ``prepare_out`` first, so that a wrong ``--out`` is refused in one line
before anything is written: a path that is a file or cannot be created or written, or a folder
that holds the other kind of output (a dataset given to ``evaluate``, a run folder to ``collect``:
its ``manifest.json`` would be overwritten).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from harness.core.errors import SumodriveError

RUN, DATASET = "run", "dataset"
_NAMES = {RUN: "an evaluation run (sumodrive evaluate)", DATASET: "a dataset (sumodrive collect)"}


def folder_kind(folder: Path) -> str | None:
    """``RUN``, ``DATASET``, or ``None`` (no manifest: empty, new or something else), read from
    the folder's ``manifest.json``; a manifest that is not a JSON object is refused, naming it."""
    path = Path(folder) / "manifest.json"
    if not path.is_file():
        return None
    try:
        manifest = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise SumodriveError(f"{path} is damaged ({type(exc).__name__}); repair or delete it, or use another --out") \
            from None  # fmt: skip
    if not isinstance(manifest, dict):
        raise SumodriveError(f"{path} is not a manifest (not a JSON object); repair or delete it, or use another --out")
    if "suite" in manifest and "agent" in manifest:
        return RUN
    if "appearance_version" in manifest and "by_weather" in manifest:
        return DATASET
    return None


def prepare_out(folder: str | os.PathLike, kind: str, flag: str = "--out") -> Path:
    """Create ``folder`` (and its parents) for output of ``kind`` (``RUN``, ``DATASET`` or any
    other name: then only the path is checked), or raise a one-line ``SumodriveError``."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise SumodriveError(f"{flag} {folder} is a file, not a folder; pass a folder path")
    found = folder_kind(folder) if folder.is_dir() else None
    if found is not None and found != kind:
        wanted = _NAMES.get(kind, kind)
        raise SumodriveError(f"{flag} {folder} holds {_NAMES[found]}, not {wanted}; use another {flag}")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SumodriveError(f"{flag} {folder} cannot be created ({exc.strerror}); pass a writable folder") from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise SumodriveError(f"{flag} {folder} is not writable; pass a writable folder")
    return folder

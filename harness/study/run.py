"""``sumodrive study SPEC.yaml``: every cell of a spec's grid, then one table and the figures.

The order of work:

1. the spec is read and checked (``harness.study.spec``): a bad spec is one line, and nothing is
   written; so are an out or cells folder that holds something else, and a cell whose folder was
   made with other settings than the spec now gives it (``cell.json``), before any work;
2. the shared expert collection is collected, or resumed, or found complete (``study.json``
   records it);
3. each cell takes its share of it: for each of its weathers, ``hours / len(weathers)`` hours of
   whole expert episodes drawn by ``model.dataset.select_episodes`` (what ``train --hours`` draws)
   with the spec's ``subset_seed``: the same share for every cell of those hours and weathers
   whatever its method or seed, and a larger share holds a smaller one; a cell whose recorded share
   differs (the collection changed) is refused;
4. the cells that are not finished run (``harness.study.cell``), in this process (``workers`` 0),
   in a fresh spawned process each, ``workers`` at a time (a process that dies with the study, even
   by ``kill -9``), or as Ray tasks (``backend`` ``ray``); after each finished cell the table and the
   figures are rewritten;
5. ``study.csv`` and ``summary.csv`` (``harness.study.table``), ``claims.csv`` and ``claims.md``
   (the paper's Fig. 3 beside ours and each of its claims that the rows can test, with a verdict:
   ``harness.study.claims``), a copy of each finished cell's
   checkpoint (``checkpoints/<cell>.pt``, a few MB: the study's folder is what gets committed, the
   cells are not), ``metrics_vs_hours.png`` and ``attention.png`` (``harness.study.figures``) are
   written into the study's folder, each atomically and only when its bytes change, so that the
   same study again, once finished, changes no file;
6. all along, each cell keeps what it finishes in the study's folder too, in its ledger
   (``<out>/ledger/<cell>/``, ``harness.study.ledger``: its markers, checkpoints, the state of the
   training in progress after each epoch, its evaluations' tables): committed with ``study.csv``,
   it lets the same study on another machine, whose cells folder is gone, go on where the ledger
   stops (the expert collection and the rounds that a training still to run reads are collected
   again, seeded, and checked to be the same episodes).

A cell's error stops the study (the other cells in flight are ended; everything recorded is kept)
and is its one line; an evaluation with failed episodes leaves its cell unfinished (the same study
again runs them again) and the study's status 1.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import os
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from sumodrive.harness.core.dataformat import MANIFEST
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import STUDY, STUDY_CELLS, check_out, prepare_out
from sumodrive.harness.core.lock import folder_lock
from sumodrive.harness.study.cell import CellJob, CellResult, EvalJob, check_record, done_steps, read_marker, run_cell
from sumodrive.harness.study.cell import step_names as cell_steps
from sumodrive.harness.study.claims import claims_frame, claims_markdown
from sumodrive.harness.study.ledger import LEDGER
from sumodrive.harness.study.spec import Study, load_spec
from sumodrive.harness.study.table import csv_bytes, study_frame, summary, write_if_changed

log = logging.getLogger(__name__)

STUDY_RECORD, CELLS_RECORD = "study.json", "cells.json"
TABLE, SUMMARY, METRICS_PNG, ATTENTION_PNG = "study.csv", "summary.csv", "metrics_vs_hours.png", "attention.png"
CLAIMS_CSV, CLAIMS_MD = "claims.csv", "claims.md"  # the study against the paper (harness.study.claims)
CHECKPOINTS = "checkpoints"  # <out>/checkpoints/<cell>.pt: the checkpoint each finished cell's rows ran
BACKENDS = ("local", "ray")


@dataclass
class StudyReport:
    """What a run of a study did: its folder, every cell, those finished before it started, those
    it ran, the evaluations left with failed episodes ``(cell, evaluation, n)``, the table and its
    summary, and the files it wrote (only those whose bytes changed)."""

    out: Path
    cells: list[str]
    already_done: list[str]
    ran: list[str] = field(default_factory=list)
    restored: list[str] = field(default_factory=list)  # cells with steps restored from the ledger
    failed: list[tuple[str, str, int]] = field(default_factory=list)
    table: pd.DataFrame = field(default_factory=pd.DataFrame)
    summary: pd.DataFrame = field(default_factory=pd.DataFrame)
    wrote: list[Path] = field(default_factory=list)


# ------------------------------------------------------------------ jobs and states


def _jobs(study: Study, shares: dict[str, tuple[str, ...]] | None, progress: bool, command: str) -> list[CellJob]:
    return [CellJob(cell=c, folder=study.cells_dir / c.id, expert=study.expert,
                    expert_episodes=shares[c.id] if shares is not None else (),
                    evaluations=tuple(EvalJob(ev, study.seeds_of(c), study.scoring) for ev in study.evaluations),
                    resources=study.resources, spec_path=str(study.path), progress=progress, command=command,
                    ledger=study.out / LEDGER / c.id)
            for c in study.cells]  # fmt: skip


def _done(job: CellJob) -> bool:
    return done_steps(job) == cell_steps(job)


def plan_study(spec: str | Path) -> list[tuple[str, str]]:
    """Each cell of ``spec`` and its state (``done``, ``k/n steps: next <step>``, ``not started``),
    read only; a cell recorded with other settings is its one-line error."""
    study = load_spec(spec)
    states = []
    for job in _jobs(study, None, False, ""):
        stored = check_record(job, study.path, episodes=False)
        kept = check_record(job, study.path, episodes=False, folder=job.ledger)
        steps, done = cell_steps(job), done_steps(job)
        in_ledger = [s for s in steps if s not in done and read_marker(job.ledger, s) is not None]
        if stored is None and kept is None:
            state = "not started"
        elif done == steps:
            state = "done"
        else:
            nxt = next((s for s in steps if s not in done and s not in in_ledger), None)
            state = f"{len(done)}/{len(steps)} steps" + (f" ({len(in_ledger)} more in the ledger)" if in_ledger else "")
            state += f", next {nxt}" if nxt is not None else ", all in the ledger"
            if nxt is not None and nxt.startswith("train-"):
                state += _epochs_done(job, int(nxt.split("-")[1]))
        states.append((job.cell.id, state))
    return states


def _epochs_done(job: CellJob, k: int) -> str:
    """`` (E/N epochs done)`` of training ``k`` in progress: the epochs its ``last.pt`` holds, in
    the cells folder or the ledger, whichever has more (where it resumes); empty when none."""
    from sumodrive.model.checkpoint import CheckpointError, read_checkpoint

    epochs = job.cell.recipe.training_epochs(k)
    done = 0
    for folder in (Path(job.folder), Path(job.ledger)):
        last = folder / f"train-{k}" / "last.pt"
        if last.is_file():
            try:
                done = max(done, int(read_checkpoint(last).meta["epoch"]) + 1)
            except (CheckpointError, KeyError, TypeError, ValueError):  # damaged: its training says so when it runs
                continue
    return f" ({done}/{epochs} epochs done)" if done else ""


# ------------------------------------------------------------------ the study


def run_study(spec: str | Path, workers: int = 1, backend: str = "local", ray_address: str | None = None,
              progress: bool = True, command: str = "") -> StudyReport:  # fmt: skip
    """Run (or resume) the study of ``spec``; see the module docstring."""
    if backend not in BACKENDS:
        raise SumodriveError(f"--backend must be one of {', '.join(BACKENDS)}; got {backend!r}")
    if workers < 0 or (workers == 0 and backend != "local"):
        raise SumodriveError(f"--workers must be >= 1 (0 = in this process, local backend); got {workers}")
    study = load_spec(spec)
    from sumodrive.model.device import resolve_device

    try:
        resolve_device(study.resources["device"])  # a device this machine lacks: now, not in the first training
    except SumodriveError as exc:
        raise SumodriveError(f"{study.path}: field 'resources.device': {str(exc).replace('--device ', '')}") \
            from None  # fmt: skip
    try:
        import matplotlib  # noqa: F401  (the figures)
        import PIL  # noqa: F401
    except ImportError:
        raise SumodriveError("sumodrive study draws its figures with matplotlib: pip install -e '.[report]'") from None
    if backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise SumodriveError("--backend ray needs the 'ray' package: pip install 'ray[default]'") from None
        if ray_address:
            from sumodrive.harness.runs.runner import check_reachable

            check_reachable(ray_address)
    where = str(study.path)
    keep = (study.path.name,) if study.path.resolve().parent == study.out.resolve() else ()
    check_out(study.out, STUDY, flag=f"{where}: out", keep=keep)
    check_out(study.cells_dir, STUDY_CELLS, flag=f"{where}: cells")
    inner = progress and workers <= 1
    for job in _jobs(study, None, inner, command):  # before any work: a cell made with other settings
        check_record(job, study.path, episodes=False)
        check_record(job, study.path, episodes=False, folder=job.ledger)
    out = prepare_out(study.out, STUDY, flag=f"{where}: out", keep=keep)
    with folder_lock(out, fix="wait for it, or give the study another out folder"):
        return _run_locked(study, out, workers, backend, ray_address, progress, inner, command)


def _run_locked(study: Study, out: Path, workers: int, backend: str, ray_address: str | None, progress: bool,
                inner: bool, command: str) -> StudyReport:  # fmt: skip
    record = _read_json(out / STUDY_RECORD) or {}
    record.update({"kind": STUDY, "spec": str(study.path), "cells": str(study.cells_dir)})
    _write_json(out / STUDY_RECORD, record)
    cells_dir = prepare_out(study.cells_dir, STUDY_CELLS, flag=f"{study.path}: cells")
    if not (cells_dir / CELLS_RECORD).is_file():
        _write_json(cells_dir / CELLS_RECORD, {"kind": STUDY_CELLS})

    record["expert"] = _expert_collection(study, record.get("expert"), progress)
    _write_json(out / STUDY_RECORD, record)
    episodes = _expert_episodes(study)
    shares = {c.id: expert_share(study, c, episodes) for c in study.cells}
    jobs = _jobs(study, shares, inner, command)
    for job in jobs:
        check_record(job, study.path)
        check_record(job, study.path, folder=job.ledger)
    frames = _attention_frames(study, jobs, episodes)  # refused now, not after the training, if wrong

    already = [j.cell.id for j in jobs if _done(j)]
    todo = [j for j in jobs if not _done(j)]
    report = StudyReport(out, [j.cell.id for j in jobs], already)
    log.info("study %s: %d cells, %d done, %d to run", study.path, len(jobs), len(already), len(todo))
    from sumodrive.harness.core.progress import progress_bar

    bar = progress_bar(len(jobs), "study", "cell", progress, initial=len(already))

    def done(job: CellJob, result: CellResult) -> None:
        if result.error is not None:
            text = result.error if result.error.startswith(f"cell {job.cell.id}") else \
                f"cell {job.cell.id}: {result.error}"  # fmt: skip
            raise SumodriveError(text)
        if result.ran:
            report.ran.append(job.cell.id)
        if result.restored:
            report.restored.append(job.cell.id)
        report.failed += [(job.cell.id, name, n) for name, n in result.failed]
        _write_table(study, jobs, out, report)
        _write_figures(study, jobs, out, report, frames)  # as cells land: a study outlasts a working stretch
        bar.update(1)

    try:
        _run_cells(study, todo, workers, backend, ray_address, done)
    finally:
        bar.close()
    _write_table(study, jobs, out, report)
    _write_figures(study, jobs, out, report, frames)
    return report


def _read_json(path: Path) -> dict | None:
    try:
        value = json.loads(Path(path).read_text())
    except FileNotFoundError:
        return None
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise SumodriveError(f"{path} is damaged ({type(exc).__name__}); delete it (the same study writes it "
                             "again)") from None  # fmt: skip
    return value if isinstance(value, dict) else None


def _write_json(path: Path, obj: dict) -> None:
    text = json.dumps(obj, indent=1, sort_keys=True) + "\n"
    write_if_changed(path, text.encode())


def _sha(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _expert_collection(study: Study, marker: dict | None, progress: bool) -> dict:
    """Collect (or resume) the shared expert collection unless study.json records it complete."""
    e = study.expert
    settings = e.collect_settings()
    manifest = e.data / MANIFEST
    if marker and marker.get("settings") == settings and manifest.is_file() and \
            _sha(manifest) == marker.get("manifest_sha256"):  # fmt: skip
        return marker
    from sumodrive.harness.data.collect import CollectConfig, collect

    log.info("study %s: the expert collection %s", study.path, e.data)
    collect(CollectConfig(town=e.town, density=e.density, weathers=e.weathers, hours=e.hours, out=e.data, seed=e.seed,
                          noise_injection=e.noise_injection, workers=study.resources["collect_workers"],
                          image_size_px=e.image_size, max_episode_s=e.max_episode_s, progress=progress))  # fmt: skip
    return {"settings": settings, "manifest_sha256": _sha(manifest)}


def _expert_episodes(study: Study) -> list:
    from sumodrive.model.dataset import list_episodes

    e = study.expert
    return [x for x in list_episodes(e.data) if x.round == 0 and x.town == e.town and x.density == e.density]


def expert_share(study: Study, cell, episodes: list) -> tuple[str, ...]:
    """The names of the cell's expert episodes among ``episodes`` (the collection's expert episodes):
    per weather of the cell, ``select_episodes``' seeded draw of ``hours / len(weathers)`` hours
    with the spec's ``subset_seed``, so that the share depends on the hours and weathers alone and
    a larger share holds a smaller one."""
    from sumodrive.model.dataset import select_episodes

    names = []
    for w in cell.weathers:
        try:
            chosen = select_episodes(episodes, weathers=(w,), hours=cell.hours / len(cell.weathers),
                                     seed=study.expert.subset_seed)  # fmt: skip
        except SumodriveError as exc:
            raise SumodriveError(f"cell {cell.id}: its {w} hours from the expert collection {study.expert.data}: "
                                 f"{exc}") from None  # fmt: skip
        names += [x.name for x in chosen]
    return tuple(sorted(names))


# ------------------------------------------------------------------ backends


def _cell_worker_init(parent_pid: int, level: int) -> None:
    from sumodrive.harness.core.workers import worker_guard

    worker_guard(parent_pid)
    logging.basicConfig(level=level, format="%(message)s")


def _run_cells(study: Study, jobs: list[CellJob], workers: int, backend: str, ray_address: str | None, done) -> None:
    if not jobs:
        return
    if workers == 0:
        for job in jobs:
            done(job, run_cell(job))
    elif backend == "ray":
        from sumodrive.harness.runs.runner import run_ray_tasks

        def lost(job: CellJob, exc: Exception) -> None:
            raise SumodriveError(f"cell {job.cell.id}: its Ray task failed ({type(exc).__name__}: "
                                 f"{' '.join(str(exc).split())[:200]}); run the same study again to resume it")

        here = os.getcwd()  # the spec's relative paths start here, wherever Ray starts its workers
        tasks = [dataclasses.replace(j, workdir=here) for j in jobs]
        by_id = {t.cell.id: j for t, j in zip(tasks, jobs, strict=True)}
        run_ray_tasks(run_cell, tasks, lambda t, result: done(by_id[t.cell.id], result), workers, ray_address,
                      num_cpus=study.resources["cpus_per_cell"], on_lost=lost)  # fmt: skip
    else:
        _run_local(jobs, workers, done)


def _run_local(jobs: list[CellJob], workers: int, done) -> None:
    """Each cell in a fresh spawned process, ``workers`` at a time. A process that dies is the
    study's error; on any error (or a signal) the processes still running are ended."""
    import multiprocessing as mp
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool

    from sumodrive.harness.core.workers import end_pool

    ctx = mp.get_context("spawn")
    queue = list(jobs)
    running: dict = {}
    level = logging.getLogger().getEffectiveLevel()
    try:
        while queue or running:
            while queue and len(running) < workers:
                job = queue.pop(0)
                pool = ProcessPoolExecutor(1, mp_context=ctx, initializer=_cell_worker_init,
                                           initargs=(os.getpid(), level))  # fmt: skip
                running[pool.submit(run_cell, job)] = (pool, job)
            finished, _ = wait(list(running), return_when=FIRST_COMPLETED)
            for fut in finished:
                pool, job = running.pop(fut)
                try:
                    result = fut.result()
                except BrokenProcessPool:
                    raise SumodriveError(f"cell {job.cell.id}: its process died (killed, out of memory or crashed); "
                                         "what it recorded is kept: run the same study again to resume it") from None
                finally:
                    pool.shutdown(wait=True)
                done(job, result)
    finally:
        for pool, _ in running.values():
            end_pool(pool)


# ------------------------------------------------------------------ outputs


def _write_table(study: Study, jobs: list[CellJob], out: Path, report: StudyReport) -> None:
    frame = study_frame(jobs, [e.name for e in study.evaluations], list(study.methods))
    report.table = frame
    report.summary = summary(frame)
    claims = claims_frame(frame, {c.recipe.name: c.recipe.pretrain is not None for c in study.cells})
    outputs = ((TABLE, csv_bytes(frame)), (SUMMARY, csv_bytes(report.summary)), (CLAIMS_CSV, csv_bytes(claims)),
               (CLAIMS_MD, claims_markdown(frame, claims, study.path.name).encode()))  # fmt: skip
    for name, data in outputs:
        if write_if_changed(out / name, data) and out / name not in report.wrote:
            report.wrote.append(out / name)
    _copy_checkpoints(frame, out, report)


def _copy_checkpoints(frame: pd.DataFrame, out: Path, report: StudyReport) -> None:
    """``<out>/checkpoints/<cell>.pt``: the checkpoint that each cell's rows name, copied when its
    sha256 (the one its evaluations recorded) is not the copy's; a checkpoint changed since then is
    left alone (the cell's own check refuses it)."""
    from sumodrive.harness.core.atomic import atomic_write_bytes

    if frame.empty:
        return
    for cell, g in frame.groupby("cell", sort=False):
        path, want = out / CHECKPOINTS / f"{cell}.pt", g["checkpoint_sha256"].iloc[0]
        if path.is_file() and _sha(path) == want:
            continue
        data = Path(g["checkpoint"].iloc[0]).read_bytes()
        if hashlib.sha256(data).hexdigest() != want:
            continue
        path.parent.mkdir(exist_ok=True)
        atomic_write_bytes(path, data)
        report.wrote.append(path)


def _representatives(study: Study, jobs: list[CellJob]) -> list[tuple[str, str]]:
    """Per method, the checkpoint of its trained cell with the most hours (then the grid's first
    weathers, λ and recipe, the smallest seed): ``(label, path)``."""
    out = []
    for method in study.methods:
        trained = [j for j in jobs if j.cell.method == method and
                   read_marker(j.folder, f"train-{len(j.cell.recipe.rounds)}") is not None]  # fmt: skip
        if not trained:
            continue
        best = max(trained, key=lambda j: (j.cell.hours, -j.cell.seed))
        marker = read_marker(best.folder, f"train-{len(best.cell.recipe.rounds)}")
        label = f"{method} {best.cell.hours:g} h seed {best.cell.seed}"
        out.append((label, marker["checkpoint"]))
    return out


def _attention_frames(study: Study, jobs: list[CellJob], episodes: list) -> tuple[str, ...]:
    """The frames of the attention figure: the spec's (each checked against the collection), else
    the middle frame of the first episode of each of the first two weathers of the largest share."""
    names = {e.name: e for e in episodes}
    if study.attention_frames is not None:
        from sumodrive.model.maskfig import parse_frame

        for fr in study.attention_frames:
            name, index = parse_frame(fr)
            if name not in names or index >= names[name].frames:
                have = f"frames 0..{names[name].frames - 1}" if name in names else "no such expert episode"
                raise SumodriveError(f"{study.path}: field 'figures.attention_frames': {fr!r}: {have} in "
                                     f"{study.expert.data}; give EPISODE:FRAME of the expert collection")  # fmt: skip
        return study.attention_frames
    share = max((j.expert_episodes for j in jobs), key=len, default=())
    frames, weathers = [], []
    for name in share:
        ep = names[name]
        if ep.weather not in weathers and len(frames) < 2:
            weathers.append(ep.weather)
            frames.append(f"{name}:{ep.frames // 2}")
    return tuple(frames)


def _write_figures(study: Study, jobs: list[CellJob], out: Path, report: StudyReport, frames) -> None:
    from sumodrive.harness.study.figures import attention_png, metrics_figure

    if not report.table.empty:
        png = metrics_figure(report.table, [e.name for e in study.evaluations], list(study.methods))
        if write_if_changed(out / METRICS_PNG, png) and out / METRICS_PNG not in report.wrote:
            report.wrote.append(out / METRICS_PNG)
    checkpoints = _representatives(study, jobs)
    if checkpoints and frames:
        png = attention_png(checkpoints, study.expert.data, frames)
        if write_if_changed(out / ATTENTION_PNG, png) and out / ATTENTION_PNG not in report.wrote:
            report.wrote.append(out / ATTENTION_PNG)

"""One cell of a study: collect → train → evaluate in a folder of its own, step by step, resumable.

A cell's folder (``<cells>/<cell id>/``)::

    cell.json           who the cell is: its settings (and their sha256), its expert episodes and
                        its evaluations; written when the cell first starts and checked on every run
    data/               the cell's own dataset: a link per expert episode of its share of the shared
                        expert collection (``episodes/<name>`` -> the collection's folder; their
                        training caches stay there, shared) and its own on-policy rounds
    pretrain/           ``sumodrive pretrain`` on its expert hours (when the recipe pretrains)
    train-0/            ``sumodrive train`` on its expert hours (from the pretrained backbone)
    train-<k>/          after round k (``sumodrive collect --driver <train-(k-1)'s checkpoint>
                        --beta B --round k`` into data/): trained again on the expert hours and
                        rounds 1..k (from the pretrained backbone, or warm-started from the last
                        checkpoint with ``warm_start``)
    eval/<name>/        ``sumodrive evaluate`` of the last checkpoint on each of the spec's suites
                        (with ``resources.keep_caches: false``, data/cache/, the training caches of
                        its rounds, is removed once its last training is done; with
                        ``resources.keep_round_images: false``, so are the image files of its
                        own rounds, as soon as a training has built their caches, whose
                        episode.json and frames.csv stay: seeded, and driven by the checkpoints
                        kept here, a round's collect makes them again)
    steps/<step>.json   the marker of each finished step: what it made (paths, sha256s, counts)

With a ledger (``harness.study.ledger``: ``<out>/ledger/<cell id>/`` in the study's folder), each
finished step is kept there too (its marker and its small files), and a step whose marker this
folder lacks and the ledger holds is restored from it instead of run: the same cell on another
machine goes on from what the ledger holds.

Every step is skipped when its marker is there; a step without one runs its command, which
resumes what a killed run left (a dataset keeps its complete episodes, a training goes on from
``last.pt``, an evaluation from its journal) or, when its output is already complete (a training
whose ``last.pt`` holds its last epoch, a pretraining whose ``pretrain.json`` counts its epochs),
is not run at all. So a cell killed anywhere (``kill -9`` included) goes on where it stopped, and a
finished cell is never written again. One process at a time works on a cell (its folder's lock).
"""

from __future__ import annotations

import json
import logging
import os
import shutil
from dataclasses import dataclass, field
from pathlib import Path

from sumodrive.harness.core.atomic import atomic_write_text
from sumodrive.harness.core.dataformat import EPISODES_DIR, MANIFEST
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import DATASET, os_error_line, prepare_out
from sumodrive.harness.core.lock import folder_lock
from sumodrive.harness.study.ledger import Ledger, content_sha256, round_episodes
from sumodrive.harness.study.spec import Cell, Evaluation, Expert, first_difference, settings_sha256

log = logging.getLogger(__name__)

CELL_RECORD = "cell.json"
CELL_KIND = "study-cell"
STEPS = "steps"


@dataclass(frozen=True)
class EvalJob:
    """One evaluation of a cell: the spec's entry with the cell's seeds."""

    evaluation: Evaluation
    seeds: tuple[int, ...]
    scoring: str

    def settings(self) -> dict:
        ev = self.evaluation
        return {"suite": ev.suite, "suite_name": ev.suite_name, "weathers": list(ev.weathers) if ev.weathers else None,
                "routes": list(ev.routes) if ev.routes else None, "seeds": list(self.seeds),
                "scoring": self.scoring}  # fmt: skip


@dataclass(frozen=True)
class CellJob:
    """All a worker needs to run one cell (picklable)."""

    cell: Cell
    folder: Path
    expert: Expert
    expert_episodes: tuple[str, ...]
    evaluations: tuple[EvalJob, ...]
    resources: dict
    spec_path: str = "the spec"
    progress: bool = False
    command: str = ""
    workdir: str | None = None
    ledger: Path | None = None  # <out>/ledger/<cell id>: where its finished steps are kept (None: nowhere)

    def record(self) -> dict:
        settings = self.cell.settings(self.expert)
        return {"kind": CELL_KIND, "cell": self.cell.id, "settings": settings,
                "settings_sha256": settings_sha256(settings), "expert_episodes": list(self.expert_episodes),
                "evaluations": {e.evaluation.name: e.settings() for e in self.evaluations}}  # fmt: skip


@dataclass
class CellResult:
    """What a cell's run did: the steps it ran, the evaluations left with failed episodes (name,
    how many) and, where it stopped on an error, that error's one line."""

    cell: str
    ran: list[str] = field(default_factory=list)
    restored: list[str] = field(default_factory=list)  # the steps restored from the ledger
    failed: list[tuple[str, int]] = field(default_factory=list)
    error: str | None = None

    @property
    def done(self) -> bool:
        return self.error is None and not self.failed


# ------------------------------------------------------------------ identity


def read_record(folder: Path) -> dict | None:
    """A cell folder's ``cell.json`` (None: the cell has not started)."""
    path = Path(folder) / CELL_RECORD
    if not path.is_file():
        return None
    try:
        record = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise SumodriveError(f"{path} is damaged ({type(exc).__name__}); delete the cell's folder to run it again") \
            from None  # fmt: skip
    if not isinstance(record, dict) or record.get("kind") != CELL_KIND or not isinstance(record.get("settings"), dict):
        raise SumodriveError(f"{path} is not a study cell's record; delete the cell's folder to run it again")
    return record


def check_record(job: CellJob, spec_path: str | Path, episodes: bool = True, folder: Path | None = None) -> dict | None:
    """The cell's stored record (in its folder, or in ``folder``: its ledger), refused in one line
    where it was made with other settings, other expert episodes (``episodes``) or another
    evaluation of the same name; None for a new cell."""
    stored = read_record(job.folder if folder is None else folder)
    if stored is None:
        return None
    now = job.record()
    cid = job.cell.id
    where = job.folder.parent if folder is None else folder.parent
    diff = first_difference(stored["settings"], now["settings"])
    if diff is not None:
        place, a, b = diff
        raise SumodriveError(f"cell {cid} in {where} was made with other settings ({place}: stored "
                             f"{_short(a)}, now {_short(b)}); restore them in {spec_path}, or give the study another "
                             f"{'cells' if folder is None else 'out'} folder (or delete "
                             f"{job.folder if folder is None else folder} to make the cell again)")  # fmt: skip
    if episodes and stored.get("expert_episodes") != now["expert_episodes"]:
        n, m = len(stored.get("expert_episodes") or []), len(now["expert_episodes"])
        raise SumodriveError(f"cell {cid} was made from other expert episodes ({n} stored, {m} now: the expert "
                             f"collection {job.expert.data} changed since); restore that collection, or give the "
                             f"study another {'cells' if folder is None else 'out'} folder")  # fmt: skip
    for name, ev in now["evaluations"].items():
        old = (stored.get("evaluations") or {}).get(name)
        if old is not None and old != ev:
            place, a, b = first_difference(old, ev) or ("(all)", old, ev)
            raise SumodriveError(f"cell {cid}'s evaluation {name!r} was made with other settings ({place}: stored "
                                 f"{_short(a)}, now {_short(b)}); restore them in {spec_path}, or give that "
                                 "evaluation another name")  # fmt: skip
    return stored


def _short(value, limit: int = 80) -> str:
    text = json.dumps(value, sort_keys=True) if not isinstance(value, str) else repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def step_names(job: CellJob) -> list[str]:
    """The cell's steps, in order."""
    names = ["data"] + (["pretrain"] if job.cell.recipe.pretrain is not None else []) + ["train-0"]
    for k in range(1, len(job.cell.recipe.rounds) + 1):
        names += [f"round-{k}", f"train-{k}"]
    return names + [f"eval-{e.evaluation.name}" for e in job.evaluations]


def read_marker(folder: Path, step: str) -> dict | None:
    path = Path(folder) / STEPS / f"{step}.json"
    if not path.is_file():
        return None
    try:
        return json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError):
        return None  # a damaged marker: the step runs again (its command resumes or finds it done)


def done_steps(job: CellJob) -> list[str]:
    return [s for s in step_names(job) if read_marker(job.folder, s) is not None]


# ------------------------------------------------------------------ running


def run_cell(job: CellJob) -> CellResult:
    """Run (or resume) one cell; its errors come back as the result's one line (never raised), so
    that a process or Ray worker returns them as they are. ``job.workdir``: the folder the spec's
    relative paths start from, where this process starts elsewhere (a Ray worker)."""
    result = CellResult(job.cell.id)
    if job.workdir is not None:
        os.chdir(job.workdir)
    try:
        _Cell(job, result).run()
    except SumodriveError as exc:
        result.error = str(exc)
    except OSError as exc:
        result.error = os_error_line(exc)
    return result


class _Cell:
    def __init__(self, job: CellJob, result: CellResult) -> None:
        self.job, self.result = job, result
        self.cell, self.folder = job.cell, Path(job.folder)
        self.res = job.resources
        self.ledger = Ledger(job.ledger) if job.ledger is not None else None

    def say(self, text: str) -> None:
        log.info("cell %s: %s", self.cell.id, text)

    def run(self) -> None:
        self.folder.mkdir(parents=True, exist_ok=True)
        with folder_lock(self.folder, fix="another sumodrive study runs this cell: wait for it, or give this one "
                                          "another cells folder"):  # fmt: skip
            stored = check_record(self.job, self.job.spec_path)
            kept = None if self.ledger is None else \
                check_record(self.job, self.job.spec_path, folder=self.ledger.folder)  # fmt: skip
            record = self.job.record()
            # an evaluation the spec no longer lists stays recorded (its folder is still there)
            record["evaluations"] = {**(kept or {}).get("evaluations", {}), **(stored or {}).get("evaluations", {}),
                                     **record["evaluations"]}  # fmt: skip
            if record != stored:
                atomic_write_text(self.folder / CELL_RECORD, json.dumps(record, indent=1, sort_keys=True) + "\n")
            if self.ledger is not None:
                self.ledger.put(CELL_RECORD, self.folder / CELL_RECORD)
            self._steps()

    # -------------------------------------------------------------- markers

    def marker(self, step: str) -> dict | None:
        return read_marker(self.folder, step)

    def mark(self, step: str, what: dict, restored: bool = False) -> dict:
        atomic_write_text(self.folder / STEPS / f"{step}.json", json.dumps(what, indent=1, sort_keys=True) + "\n")
        (self.result.restored if restored else self.result.ran).append(step)
        return what

    def kept(self, step: str) -> dict | None:
        """The ledger's marker of ``step`` (None: no ledger, or not kept there)."""
        return None if self.ledger is None else self.ledger.marker(step)

    def step(self, name: str, make, restore=None) -> dict:
        """Step ``name``: its marker here; else restored from the ledger (``restore(kept marker)``
        gives the marker to write here); else made (``make()``). Then kept in the ledger."""
        done = self.marker(name)
        if done is None:
            kept = self.kept(name) if restore is not None else None
            if kept is not None:
                self.say(f"{name}: from the ledger {self.ledger.folder}")
                done = self.mark(name, restore(kept), restored=True)
            else:
                self.say(name)
                done = self.mark(name, make())
        self.keep(name, done)
        return done

    def pending_training(self, after: int) -> bool:
        """Whether a training from ``train-<after>`` on (the pretraining with ``after`` -1) is
        neither finished here nor kept in the ledger: one that reads the data."""
        names = [f"train-{k}" for k in range(max(after, 0), len(self.cell.recipe.rounds) + 1)]
        if after < 0 and self.cell.recipe.pretrain is not None:
            names.insert(0, "pretrain")
        return any(self.marker(n) is None and self.kept(n) is None for n in names)

    # -------------------------------------------------------------- the ledger

    def keep(self, step: str, marker: dict) -> None:
        """Keep a finished step in the ledger, once: its files, then its marker (the commit point)."""
        if self.ledger is None or self.ledger.marker(step) is not None:
            return
        kind = step.split("-", 1)[0]
        if kind in ("data", "round") and "content_sha256" not in marker:
            marker = {**marker, "content_sha256": self._content(step)}
        elif kind == "pretrain":
            for name in ("backbone.pt", "pretrain.json"):
                self.ledger.put(f"pretrain/{name}", self.folder / "pretrain" / name)
        elif kind == "train":
            name = Path(marker["checkpoint"]).name
            self.ledger.put(f"{step}/{name}", self.folder / step / name)
            self.ledger.put(f"{step}/metrics.csv", self.folder / step / "metrics.csv")
            for other in ("best.pt", "last.pt"):  # the training's state in progress, no longer needed
                if other != name:
                    self.ledger.drop(f"{step}/{other}")
        elif kind == "eval":
            run = Path(marker["run"])
            for path in sorted(run.iterdir()):
                if path.is_file() and not path.name.startswith("."):
                    self.ledger.put(f"eval/{step[5:]}/{path.name}", path)
        self.ledger.put_marker(step, marker)

    def _content(self, step: str) -> str:
        data = self.folder / "data"
        if step == "data":
            return content_sha256(data, self.job.expert_episodes)
        return content_sha256(data, round_episodes(data, int(step.split("-")[1])))

    def keep_epoch(self, k: int) -> None:
        """After each epoch of ``train-<k>``: its state in progress, so that it resumes from that epoch."""
        out = self.folder / f"train-{k}"
        for name in ("best.pt", "metrics.csv", "last.pt"):  # last.pt, the commit point, last
            if (out / name).is_file():
                self.ledger.put(f"train-{k}/{name}", out / name)

    def _restore_collected(self, step: str, kept: dict, collect, after: int) -> dict:
        """A collected step from the ledger: collected again where a training still to run (from
        ``train-<after>`` on) reads it, its content checked against the kept one's; else the kept
        marker as it is."""
        if not self.pending_training(after):
            return kept
        made = collect()  # its marker names its content
        want = kept.get("content_sha256")
        if want is not None and made["content_sha256"] != want:
            raise SumodriveError(f"cell {self.cell.id}: {step} collected again does not give the episodes its "
                                 f"ledger {self.ledger.folder} recorded (content sha256 {made['content_sha256'][:12]}, "
                                 f"recorded {want[:12]}): the collection is not reproducible on this machine; "
                                 f"delete {self.ledger.folder} and {self.folder} to make the cell again")  # fmt: skip
        return made

    def _restore_file(self, step: str, kept: dict, rel: str, sha_key: str, local: Path) -> None:
        sha = self.ledger.get(rel, local) if self.ledger.has(rel) else None
        if sha != kept[sha_key]:
            raise SumodriveError(f"cell {self.cell.id}: the ledger's {self.ledger.path(rel)} is missing or is not "
                                 f"what {step} recorded (sha256 {kept[sha_key][:12]}); restore it from git, or delete "
                                 f"{self.ledger.folder} to make the cell again")  # fmt: skip

    def _restore_pretrain(self, kept: dict) -> dict:
        local = self.folder / "pretrain" / "backbone.pt"
        self._restore_file("pretrain", kept, "pretrain/backbone.pt", "sha256", local)
        if self.ledger.has("pretrain/pretrain.json"):
            self.ledger.get("pretrain/pretrain.json", self.folder / "pretrain" / "pretrain.json")
        return {**kept, "backbone": str(local)}

    def _restore_train(self, k: int, kept: dict) -> dict:
        name = Path(kept["checkpoint"]).name
        local = self.folder / f"train-{k}" / name
        self._restore_file(f"train-{k}", kept, f"train-{k}/{name}", "sha256", local)
        if self.ledger.has(f"train-{k}/metrics.csv"):
            self.ledger.get(f"train-{k}/metrics.csv", local.parent / "metrics.csv")
        return {**kept, "checkpoint": str(local)}

    def _restore_eval(self, name: str, kept: dict) -> dict:
        out = self.folder / "eval" / name
        files = self.ledger.files(f"eval/{name}")
        if "episodes.csv" not in files or "manifest.json" not in files:
            raise SumodriveError(f"cell {self.cell.id}: the ledger's {self.ledger.path(f'eval/{name}')} lacks the "
                                 "evaluation's tables; restore them from git, or delete its eval-" + name + " marker "
                                 f"in {self.ledger.path('steps')} to evaluate again")  # fmt: skip
        for f in files:
            self.ledger.get(f"eval/{name}/{f}", out / f)
        return {**kept, "run": str(out)}

    # -------------------------------------------------------------- the steps

    def _steps(self) -> None:
        recipe = self.cell.recipe
        data = self.folder / "data"
        self.step("data", lambda: self._data(data),
                  lambda kept: self._restore_collected("data", kept, lambda: self._data(data), -1))
        backbone = None
        if recipe.pretrain is not None:
            backbone = Path(self.step("pretrain", lambda: self._pretrain(data), self._restore_pretrain)["backbone"])
        ckpt = None
        for k in range(len(recipe.rounds) + 1):
            if k > 0:
                rnd = recipe.rounds[k - 1]
                driver = self._checked(f"train-{k - 1}")

                def collect(k=k, rnd=rnd, driver=driver):
                    return self._round(data, k, rnd, driver)

                self.step(f"round-{k}", collect,
                          lambda kept, k=k, collect=collect: self._restore_collected(f"round-{k}", kept, collect, k))
            start = {"backbone": backbone} if (k == 0 or not recipe.rounds[k - 1].warm_start) else {"init_from": ckpt}
            epochs = recipe.training_epochs(k)
            self.step(f"train-{k}", lambda k=k, start=start, epochs=epochs: self._train(data, k, epochs, **start),
                      lambda kept, k=k: self._restore_train(k, kept))
            ckpt = self._checked(f"train-{k}")
            if k > 0 and f"train-{k}" in self.result.ran and not self.res["keep_round_images"]:
                # the training just made built the caches of rounds 1..k, which the later trainings
                # read; their images are not read again (a restored training built none: kept)
                _drop_round_images(data)
        if not self.res["keep_caches"]:  # the training caches of its own rounds (the shared ones stay)
            shutil.rmtree(data / "cache", ignore_errors=True)
        if not self.res["keep_round_images"]:  # no step reads them again (each is marked done)
            _drop_round_images(data)
        for ev in self.job.evaluations:
            name = f"eval-{ev.evaluation.name}"
            if self.marker(name) is None and self.kept(name) is not None:
                self.step(name, None, lambda kept, n=ev.evaluation.name: self._restore_eval(n, kept))
            elif self.marker(name) is None:
                self.say(name)
                made = self._evaluate(ev, ckpt)
                if made is not None:
                    self.keep(name, self.mark(name, made))
            else:
                self.keep(name, self.marker(name))

    def _checked(self, step: str) -> Path:
        """A training step's checkpoint, as its marker recorded it (refused where it changed since)."""
        from sumodrive.model.train import file_sha256

        m = self.marker(step)
        path = Path(m["checkpoint"])
        if not path.is_file() or file_sha256(path) != m["sha256"]:
            raise SumodriveError(f"cell {self.cell.id}: {path} is missing or changed since {step} recorded it "
                                 f"(sha256 {m['sha256'][:12]}); delete the cell's folder {self.folder} to make it "
                                 "again")  # fmt: skip
        return path

    def _data(self, data: Path) -> dict:
        """The cell's dataset: a link per expert episode of its share, then its manifest."""
        from sumodrive.harness.data.collect import write_manifest

        prepare_out(data, DATASET, flag=f"cell {self.cell.id}'s data folder")
        episodes = data / EPISODES_DIR
        episodes.mkdir(exist_ok=True)
        source = Path(self.job.expert.data) / EPISODES_DIR
        with folder_lock(data):
            for name in self.job.expert_episodes:
                # a relative link: the cells and the collection may move together
                target = Path(os.path.relpath((source / name).resolve(), episodes.resolve()))
                link = episodes / name
                if link.is_symlink() and Path(os.readlink(link)) == target:
                    continue
                if link.exists() or link.is_symlink():
                    raise SumodriveError(f"{link} is not the link to the expert episode {source / name} it should be; "
                                         f"delete {data} to make the cell's data again")  # fmt: skip
                tmp = episodes / f".link-{name}.tmp"
                tmp.unlink(missing_ok=True)
                tmp.symlink_to(target, target_is_directory=True)
                os.replace(tmp, link)
            manifest = write_manifest(data)
        expert = manifest["by_round"].get("0", {"frames": 0, "hours": 0.0})  # (its rounds, if any, are not these)
        return {"data": str(data), "expert_data": str(self.job.expert.data), "episodes": len(self.job.expert_episodes),
                "frames": expert["frames"], "hours": expert["hours"],
                "manifest_sha256": _sha_of(data / MANIFEST),
                "content_sha256": self._content("data")}  # fmt: skip

    def _pretrain(self, data: Path) -> dict:
        from sumodrive.model.pretrain import PretrainConfig, pretrain
        from sumodrive.model.train import file_sha256

        p = self.cell.recipe.pretrain
        out = self.folder / "pretrain"
        backbone = out / "backbone.pt"
        if not _pretrained(out, p["epochs"]):
            pretrain(PretrainConfig(data=(data,), out=out, preset=self.cell.recipe.preset,
                                    towns=(self.job.expert.town,),
                                    epochs=p["epochs"], lr=p["lr"], batch_size=p["batch_size"],
                                    frame_stride=p["frame_stride"], standstill_keep=p["standstill_keep"],
                                    augment=p["augment"], seed=self.cell.seed, threads=self.res["threads"],
                                    loader_workers=self.res["loader_workers"], progress=self.job.progress))  # fmt: skip
        return {"backbone": str(backbone), "sha256": file_sha256(backbone), "epochs": p["epochs"]}

    def _round(self, data: Path, k: int, rnd, driver: Path) -> dict:
        from sumodrive.harness.data.collect import CollectConfig, collect

        e = self.job.expert
        manifest = collect(CollectConfig(town=e.town, density=e.density, weathers=self.cell.weathers, hours=rnd.hours,
                                         out=data, seed=self.cell.seed, workers=self.res["collect_workers"],
                                         image_size_px=e.image_size, max_episode_s=e.max_episode_s,
                                         progress=self.job.progress, driver=str(driver), beta=rnd.beta, round=k,
                                         segment_s=self.cell.recipe.segment_s))  # fmt: skip
        mine = manifest["by_round"].get(str(k), {"frames": 0, "episodes": 0})
        return {"round": k, "driver": str(driver), "beta": rnd.beta, "episodes": mine["episodes"],
                "frames": mine["frames"], "manifest_sha256": _sha_of(data / MANIFEST),
                "content_sha256": self._content(f"round-{k}")}  # fmt: skip

    def _train(self, data: Path, k: int, epochs: int, backbone: Path | None = None, init_from: Path | None = None):
        from sumodrive.model.checkpoint import read_checkpoint
        from sumodrive.model.train import TrainConfig, file_sha256, read_manifest, train

        out = self.folder / f"train-{k}"
        if not _trained(out, epochs, read_manifest(data)[1]):
            self._resume_from_ledger(k)
            after = None if self.ledger is None else (lambda k=k: self.keep_epoch(k))
            train(TrainConfig(data=data, out=out, preset=self.cell.recipe.preset, method=self.cell.method,
                              att_weight=self.cell.att_weight, epochs=epochs, seed=self.cell.seed,
                              backbone_weights=backbone, init_from=init_from, threads=self.res["threads"],
                              loader_workers=self.res["loader_workers"], progress=self.job.progress,
                              device=self.res["device"], after_epoch=after))  # fmt: skip
        ckpt = out / f"{self.cell.recipe.checkpoint}.pt"
        meta = read_checkpoint(ckpt).meta
        return {"checkpoint": str(ckpt), "sha256": file_sha256(ckpt), "epochs": epochs, "epoch": meta["epoch"],
                "dataset_sha256": meta["dataset_sha256"], "hours_used": meta["hours_used"],
                "rounds_used": meta["rounds_used"], "val_objective": meta["val_objective"]}  # fmt: skip

    def _resume_from_ledger(self, k: int) -> None:
        """A training the ledger holds in progress, further on than this folder's: its state copied
        here, so that the training resumes after the ledger's last epoch."""
        if self.ledger is None or not self.ledger.has(f"train-{k}/last.pt"):
            return
        out = self.folder / f"train-{k}"
        if _epoch_of(self.ledger.path(f"train-{k}/last.pt")) <= _epoch_of(out / "last.pt"):
            return
        self.say(f"train-{k}: resuming from the ledger's {self.ledger.path(f'train-{k}/last.pt')}")
        for name in ("metrics.csv", "best.pt", "last.pt"):  # last.pt, the commit point, last
            if self.ledger.has(f"train-{k}/{name}"):
                self.ledger.get(f"train-{k}/{name}", out / name)

    def _evaluate(self, ev: EvalJob, ckpt: Path) -> dict | None:
        from sumodrive.harness.runs.runner import RunConfig, evaluate
        from sumodrive.harness.runs.schemas import read_manifest

        out = self.folder / "eval" / ev.evaluation.name
        report = evaluate(RunConfig(suite=ev.evaluation.suite, agent=str(ckpt), seeds=ev.seeds,
                                    routes=ev.evaluation.routes, weathers=ev.evaluation.weathers,
                                    workers=self.res["eval_workers"], scoring=ev.scoring, out=out,
                                    command=self.job.command, progress=self.job.progress,
                                    device=self.res["device"]))  # fmt: skip
        if report.failed:
            self.say(f"{len(report.failed)} episode(s) of {ev.evaluation.name} failed; the same study again runs "
                     "them again")  # fmt: skip
            self.result.failed.append((ev.evaluation.name, len(report.failed)))
            return None
        agent = read_manifest(out)["agent"]
        return {"run": str(out), "checkpoint": str(ckpt), "checkpoint_sha256": agent["sha256"],
                "episodes": len(report.planned)}  # fmt: skip


def _drop_round_images(data: Path) -> None:
    """Remove the image files of the cell's own rounds (the real folders of ``data/episodes/``;
    its links, the shared expert episodes, are left alone), keeping each episode's record."""
    for episode in sorted((data / EPISODES_DIR).iterdir()):
        if episode.is_symlink() or not episode.is_dir():
            continue
        for image in episode.glob("*.png"):
            image.unlink()


def _sha_of(path: Path) -> str:
    import hashlib

    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _pretrained(out: Path, epochs: int) -> bool:
    """A pretraining that finished ``epochs`` epochs (its pretrain.json's count and backbone.pt)."""
    from sumodrive.model.train import file_sha256

    try:
        meta = json.loads((out / "pretrain.json").read_text())
        return meta.get("epochs_done") == epochs and meta.get("backbone_sha256") == file_sha256(out / "backbone.pt")
    except (OSError, ValueError):
        return False


def _epoch_of(last: Path) -> int:
    """The last finished epoch a training's ``last.pt`` holds (-1: none, or unreadable)."""
    from sumodrive.model.checkpoint import CheckpointError, read_checkpoint

    if not Path(last).is_file():
        return -1
    try:
        return int(read_checkpoint(last).meta.get("epoch", -1))
    except (CheckpointError, OSError, TypeError, ValueError):
        return -1


def _trained(out: Path, epochs: int, dataset_sha256: str) -> bool:
    """A training whose ``last.pt`` holds its last epoch, on this dataset."""
    from sumodrive.model.checkpoint import CheckpointError, read_checkpoint

    if not (out / "last.pt").is_file():
        return False
    try:
        meta = read_checkpoint(out / "last.pt").meta
    except (CheckpointError, OSError):
        return False
    return meta.get("epoch") == epochs - 1 and meta.get("dataset_sha256") == dataset_sha256

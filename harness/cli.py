"""The ``sumodrive`` command: parse, validate, call one function per subcommand.

Heavy imports (libsumo, numba, torch) happen inside the subcommand that needs them. ``main`` is
the one error boundary: a ``SumodriveError``, an ``OSError`` (a full disk, a read-only folder, a
name too long, a folder given for a file...), a validation error and a bad flag each become one
line ``error: <what, naming the path or flag>; <the fix>`` on stderr and exit status 2, with no
traceback; the workers' failures are re-raised here too. Every numeric flag is bounded by a type
of ``harness.core.argtypes``.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from sumodrive.harness.core import argtypes as T
from sumodrive.harness.core.argtypes import nonnegative_int
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import os_error_line


def _towns(args) -> int:
    from sumodrive.harness.maps.towns import TOWN_NAMES, build_town

    if args.action == "build":
        names = [args.name] if args.name is not None else list(TOWN_NAMES)  # '' is no town, not all
        for n in names:
            if n not in TOWN_NAMES:
                raise SumodriveError(f"unknown town {n!r}; valid towns: {', '.join(TOWN_NAMES)}")
        for n in names:
            path = build_town(n)
            print(f"built {n}: {path}")
        return 0
    from sumodrive.harness.maps.towninfo import town_table

    print(town_table())
    return 0


def _suites(args) -> int:
    from sumodrive.harness.core.config import load_suite, suite_names

    rows = [("suite", "town", "protocol", "routes", "density", "weathers")]
    for name in suite_names():
        s = load_suite(name)
        rows.append((name, s.town, s.protocol, str(len(s.routes)), s.density, ",".join(s.weathers)))
    print(_table(rows))
    return 0


def _render(args) -> int:
    from sumodrive.harness.core.config import density_counts, get_weather, load_weathers
    from sumodrive.harness.maps.towns import TOWN_NAMES

    if args.town not in TOWN_NAMES:
        raise SumodriveError(f"unknown town {args.town!r}; valid towns: {', '.join(TOWN_NAMES)}")
    density_counts(args.town, args.density)  # an unknown density is refused before --out is made
    if args.weather not in load_weathers():
        get_weather(args.weather)  # raises with the list of valid names
    from sumodrive.harness.runs.render_tool import render_to_folder

    paths = render_to_folder(
        args.town,
        args.weather,
        args.seed,
        args.density,
        args.warmup,
        args.out,
        dump_scene=args.dump_scene,
        export_scene=args.export_scene,
        progress=not args.no_progress,
    )
    print(f"wrote {len(paths)} files to {args.out}")
    return 0


def name_list(text: str | None, flag: str) -> tuple[str, ...] | None:
    """Comma-separated names (``--weathers``, ``--towns``, ``--data``) in order; a repeat is refused
    (it would count an episode twice)."""
    if text is None:
        return None
    names = tuple(w.strip() for w in text.split(",") if w.strip())
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise SumodriveError(f"{flag} {text!r} names {', '.join(twice)} twice; give each once")
    return names


def _evaluate(args) -> int:
    from sumodrive.harness.runs.agents import DEFAULT_AGENT
    from sumodrive.harness.runs.runner import RunConfig, evaluate

    cfg = RunConfig(
        suite=args.suite,
        agent=args.agent or DEFAULT_AGENT,
        seeds=tuple(int_list(args.seeds, "--seeds")) if args.seeds else None,
        routes=tuple(int_list(args.routes, "--routes")) if args.routes else None,
        weathers=name_list(args.weathers, "--weathers") if args.weathers else None,
        workers=args.workers,
        backend=args.backend,
        ray_address=args.ray_address,
        scoring=args.scoring,
        out=args.out,
        command=" ".join(["sumodrive", *sys.argv[1:]]),
        progress=not args.no_progress,
        device=args.device,
        agent_timeout_s=args.agent_timeout,
        sensor_rules=not args.no_sensor_rules,
    )
    report = evaluate(cfg)
    ep = report.episodes
    rows = [("route", "weather", "seed", "status", "RC", "IS", "DS", "steps")]
    for r in ep.itertuples(index=False):
        rows.append((str(r.route_id), r.weather, str(r.seed), r.status, f"{r.route_completion:.1f}",
                     f"{r.infraction_score:.3f}", f"{r.driving_score:.1f}", str(r.steps)))  # fmt: skip
    print(_table(rows))
    print()
    srows = [("weather", "seeds", "episodes", "SR", "DS", "RC", "IS")]
    for r in report.summary.itertuples(index=False):
        srows.append((r.weather, str(r.n_seeds), str(r.n_episodes), _pm(r.sr_mean, r.sr_std),
                      _pm(r.ds_mean, r.ds_std), _pm(r.rc_mean, r.rc_std), _pm(r.is_mean, r.is_std, 3)))  # fmt: skip
    print(_table(srows))
    rebuilt = f", {len(report.rebuilt)} step log(s) rebuilt" if report.rebuilt else ""
    print(f"\nresults: {report.out} ({len(report.ran)} run, {len(report.skipped)} already recorded{rebuilt})")
    if report.no_step_log:
        names = ", ".join(map(str, report.no_step_log[:6])) + (" ..." if len(report.no_step_log) > 6 else "")
        print(f"note: {len(report.no_step_log)} recorded episode(s) have no step log: {names} (replay --check compares "
              "their trajectory_sha256 only)", file=sys.stderr)  # fmt: skip
    if report.agent_timeouts:
        names, n = ", ".join(map(str, report.agent_timeouts)), len(report.agent_timeouts)
        print(f"note: the agent-call limit (--agent-timeout {args.agent_timeout:g} s) ended {n} "
              f"episode(s): {names}; such an episode depends on the machine's speed and does not replay bit for bit "
              "(manifest.json: agent_timeouts)", file=sys.stderr)  # fmt: skip
    if report.failed:
        names = "; ".join(f"{k} ({status})" for k, status in report.failed)
        print(f"error: {len(report.failed)} episode(s) failed: {names}", file=sys.stderr)
        return 1
    return 0


def _pm(mean: float, std: float, digits: int = 1) -> str:
    return f"{mean:.{digits}f}" if std != std else f"{mean:.{digits}f} ± {std:.{digits}f}"


def _replay(args) -> int:
    from sumodrive.harness.runs.replay import replay

    try:
        from sumodrive.harness.runs.results import EpisodeKey

        key = EpisodeKey.parse(args.episode)
    except ValueError:
        raise SumodriveError(
            f"--episode must be ROUTE:WEATHER:SEED, e.g. 0:ClearNoon:0; got {args.episode!r}"
        ) from None
    if args.video and Path(args.video).suffix.lower() != ".mp4":
        raise SumodriveError(f"--video writes MP4: give a .mp4 file name, got {args.video}")
    if args.fcd and Path(args.fcd).suffix.lower() != ".xml":
        raise SumodriveError(f"--fcd writes SUMO FCD XML: give a .xml file name, got {args.fcd}")
    from sumodrive.harness.core.folders import check_file_out

    for flag, path in (("--video", args.video), ("--fcd", args.fcd)):
        if path:
            check_file_out(path, flag)  # before the episode runs, not after it
    res = replay(args.run_dir, key, video=args.video, fcd=args.fcd, fps=args.fps, scale=args.scale, device=args.device,
                 progress=not args.no_progress)  # fmt: skip
    print(f"episode {key}: {res.status}, {res.steps} steps")
    print(f"recorded trajectory_sha256 {res.recorded_sha256}")
    print(f"replayed trajectory_sha256 {res.replayed_sha256}")
    if res.log_mismatch_step is not None:
        print(f"step log differs from the replay at step {res.log_mismatch_step}")
    if res.log_missing is not None:
        print(f"step log {res.log_missing} is missing: the replay is compared with the recorded trajectory_sha256 only "
              "(the same evaluate again rebuilds the log)")  # fmt: skip
    if res.agent_timeout:
        print(f"note: episode {key} was ended by the agent-call limit (--agent-timeout), which depends on the "
              "machine's speed: it need not replay bit for bit", file=sys.stderr)  # fmt: skip
    for path in (args.video, args.fcd):
        if path:
            print(f"wrote {path}")
    if args.check:
        if not res.matches:
            if res.code_note:
                print(f"note: {res.code_note}", file=sys.stderr)
            print("check: MISMATCH", file=sys.stderr)
            return 1
        print("check: identical")
    return 0


def _rescore(args) -> int:
    from sumodrive.harness.core.lock import folder_lock
    from sumodrive.harness.runs.replay import read_manifest
    from sumodrive.harness.runs.results import rescore
    from sumodrive.harness.runs.schemas import TablesManifest

    manifest = read_manifest(args.run_dir, TablesManifest)
    with folder_lock(args.run_dir, fix="wait for it, then rescore"):  # rescore writes tables into the folder
        ep_path, sum_path, lb_path = rescore(args.run_dir, args.scoring, manifest["weathers"],
                                             progress=not args.no_progress)  # fmt: skip
    print(f"wrote {ep_path}, {sum_path} and {lb_path}")
    if args.scoring != manifest["scoring"]:
        print(f"note: detection settings (lane margin, collision dedup) stay those of {manifest['scoring']}")
    return 0


def _collect(args) -> int:
    from pathlib import Path

    from sumodrive.harness.data.collect import CollectConfig, collect

    weathers = name_list(args.weathers, "--weathers")
    config = CollectConfig(
        town=args.town, density=args.density, weathers=weathers, hours=args.hours, out=Path(args.out),
        seed=args.seed, noise_injection=args.noise_injection, workers=args.workers,
        image_size_px=args.image_size, max_episode_s=args.max_episode_s, progress=not args.no_progress,
        driver=args.driver, beta=args.beta, round=args.round, segment_s=args.segment_s,
        allow_test_weather=args.allow_test_weather,
    )  # fmt: skip
    m = collect(config)
    print(f"{args.out}: {m['episodes']} episodes, {m['frames']} frames, {m['hours']:.4f} h"
          f" ({m['policy_frames']} driven by a policy)")  # fmt: skip
    return 0


def _masks(args) -> int:
    from sumodrive.harness.core.folders import check_file_out
    from sumodrive.model.maskfig import mask_figure

    check_file_out(args.out, "--out")
    path = mask_figure(args.data, args.frame, args.out, n_frames=args.n_frames, step=args.step,
                       progress=not args.no_progress)  # fmt: skip
    print(f"wrote {path}")
    return 0


def _train(args) -> int:
    import logging
    import os
    from pathlib import Path

    from sumodrive.model.presets import get_preset
    from sumodrive.model.train import TrainConfig, train

    logging.basicConfig(level=logging.INFO, format="%(message)s")
    weathers = name_list(args.weathers, "--weathers") if args.weathers else None
    if args.backbone_weights and Path(args.backbone_weights).is_dir():  # a pretraining folder: its backbone.pt
        folder = Path(args.backbone_weights)
        if not (folder / "backbone.pt").is_file():
            what = "holds a pretraining that finished no epoch" if (folder / "pretrain.json").is_file() else \
                "is not a pretraining folder"  # fmt: skip
            raise SumodriveError(f"--backbone-weights {folder} {what} (no backbone.pt); run sumodrive pretrain "
                                 f"--out {folder}, or pass a weights file")  # fmt: skip
        args.backbone_weights = str(folder / "backbone.pt")
    for flag in ("backbone_weights", "mask_predictor", "init_from"):
        value = getattr(args, flag)
        if value and not Path(value).is_file():
            raise SumodriveError(f"--{flag.replace('_', '-')}: no file {value!r}")
    preset = get_preset(args.preset)
    overrides = {k: v for k, v in (("frame_stride", args.frame_stride), ("standstill_keep", args.standstill_keep),
                                   ("precision", args.precision), ("speed_loss_weight", args.speed_weight),
                                   ("balance_bins", args.balance_bins or None), ("augment", args.augment),
                                   ("aux_weight", args.aux_weight), ("attention_fp32", args.attention_fp32))
                 if v is not None}  # fmt: skip
    if overrides:
        try:
            preset = dataclasses.replace(preset, **overrides)
        except ValueError as e:
            raise SumodriveError(f"--frame-stride / --standstill-keep / --speed-weight / --aux-weight: {e}") from None
    cfg = TrainConfig(
        data=Path(args.data), out=Path(args.out or f"results/runs/train/{args.method}"), preset=preset,
        method=args.method, att_weight=args.att_weight, hours=args.hours, weathers=weathers,
        noisy_masks=args.noisy_masks, epochs=args.epochs, seed=args.seed, batch_size=args.batch_size,
        backbone_weights=Path(args.backbone_weights) if args.backbone_weights else None,
        init_from=Path(args.init_from) if args.init_from else None,
        mask_predictor=Path(args.mask_predictor) if args.mask_predictor else None,
        allow_appearance_mismatch=args.allow_appearance_mismatch, loader_workers=args.loader_workers,
        threads=args.threads, progress=not args.no_progress, device=args.device,
        allow_test_weather=args.allow_test_weather,
    )  # fmt: skip
    res = train(cfg)
    if os.environ.get("RANK", "0") != "0":  # torchrun: rank 0 reports
        return 0
    print(f"{res.out}: epochs {res.start_epoch}..{res.epochs - 1}, best objective {res.best_val_loss:.4f}, "
          f"{res.samples_per_s:.1f} samples/s; wrote {res.best}, {res.last}, {res.metrics}")  # fmt: skip
    return 0


def _pretrain(args) -> int:
    import logging
    from pathlib import Path

    from sumodrive.model.presets import get_preset
    from sumodrive.model.pretrain import PretrainConfig, pretrain

    logging.basicConfig(level=logging.INFO, format="%(message)s")
    data = tuple(Path(d) for d in name_list(args.data, "--data"))
    towns = name_list(args.towns, "--towns")
    cfg = PretrainConfig(data=data, out=Path(args.out), preset=get_preset(args.preset), towns=towns,
                         epochs=args.epochs, lr=args.lr, batch_size=args.batch_size, frame_stride=args.frame_stride,
                         standstill_keep=args.standstill_keep, augment=not args.no_augment, seed=args.seed,
                         allow_test_weather=args.allow_test_weather, threads=args.threads,
                         loader_workers=args.loader_workers, progress=not args.no_progress)  # fmt: skip
    meta = pretrain(cfg)
    print(f"{args.out}: {meta['epochs_done']} epochs on {len(meta['episodes'])} episodes "
          f"({meta['hours_used']:.2f} h); wrote {Path(args.out) / 'backbone.pt'}")  # fmt: skip
    return 0


def _train_masks(args) -> int:
    import logging
    from pathlib import Path

    from sumodrive.model.presets import get_preset
    from sumodrive.model.train_masks import MaskTrainConfig, train_masks
    from sumodrive.model.u2net import U2NetConfig

    logging.basicConfig(level=logging.INFO, format="%(message)s")
    cfg = MaskTrainConfig(data=Path(args.data), out=Path(args.out), preset=get_preset(args.preset), epochs=args.epochs,
                          seed=args.seed, net=U2NetConfig(width=args.width), progress=not args.no_progress)  # fmt: skip
    res = train_masks(cfg)
    last = res.rows[-1]
    print(f"{args.out}: {len(res.rows)} epochs, train loss {last['train_loss']:.4f}, val loss {last['val_loss']:.4f}; "
          f"wrote {res.best}, {res.last}, {res.metrics}")  # fmt: skip
    return 0


def _attention(args) -> int:
    from sumodrive.harness.core.folders import check_file_out
    from sumodrive.model.attention_fig import attention_figure

    check_file_out(args.out, "--out")
    if Path(args.out).suffix.lower() != ".png":  # not after the cache is built, and no user's other file
        raise SumodriveError(f"--out writes a PNG: give a .png file name, got {args.out}")
    print(f"wrote {attention_figure(args.checkpoint, args.data, args.frame, args.out, progress=not args.no_progress)}")
    return 0


def _study(args) -> int:
    import logging
    import shlex

    from sumodrive.harness.study import plan_study, run_study

    if args.plan:
        rows = [("cell", "state")] + plan_study(args.spec)
        print(_table(rows))
        return 0
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    report = run_study(args.spec, workers=args.workers, backend=args.backend, ray_address=args.ray_address,
                       progress=not args.no_progress, command=shlex.join(["sumodrive", *args.argv]))  # fmt: skip
    s = report.summary
    if not s.empty:
        rows = [("evaluation", "method", "λ", "hours", "weathers", "recipe", "seeds", "SR", "DS", "RC", "IS")]
        for r in s.to_dict("records"):
            rows.append((r["suite"], r["method"], r["att_weight"], f"{r['hours']:g}", r["weathers"], r["recipe"],
                         str(r["seeds"]), _pm(r["SR_mean"], r["SR_std"]), _pm(r["DS_mean"], r["DS_std"]),
                         _pm(r["RC_mean"], r["RC_std"]), _pm(r["IS_mean"], r["IS_std"], 3)))  # fmt: skip
        print(_table(rows))
        print()
    n_rows = len(report.table)
    wrote = ", ".join(str(p) for p in report.wrote) or "nothing (every file was up to date)"
    restored = f", {len(report.restored)} restored from its ledger" if report.restored else ""
    print(f"study {report.out}: {len(report.cells)} cells ({len(report.ran)} run now{restored}, "
          f"{len(report.already_done)} done before), {n_rows} rows in {report.out / 'study.csv'}; "
          f"wrote {wrote}")  # fmt: skip
    if report.failed:
        names = "; ".join(f"{c} {e} ({n})" for c, e, n in report.failed)
        print(f"error: evaluations with failed episodes: {names}; the same study again runs them again",
              file=sys.stderr)  # fmt: skip
        return 1
    return 0


def _report(args) -> int:
    import shlex

    from sumodrive.harness.runs.report import read_runs, scoring_warning, write_report

    labels = [x.strip() for x in args.labels.split(",")] if args.labels is not None else None
    runs = read_runs(args.run_dirs, labels)
    res = write_report(runs, args.out, title=args.title, command=shlex.join(["sumodrive", *args.argv]),
                       force=args.force, progress=not args.no_progress)  # fmt: skip
    if scoring_warning(runs):
        print(f"warning: {scoring_warning(runs)}")
    for r in runs:
        for note in r.notes:
            print(f"note: {r.label}: {note}")
    print(f"wrote {res.page} ({len(runs)} run(s), {res.n_figures} figures, {res.size_bytes / 1024:.0f} KiB)")
    return 0


#: The most integers a list flag (``--seeds``, ``--routes``) may name: more seeds than this is a typo.
MAX_LIST = 10_000


def int_list(text: str, flag: str) -> list[int]:
    """Parse '0,1,2' or '0-4,7' into a list of distinct non-negative integers, in order; an empty
    item, a reversed range, a repeat or more than ``MAX_LIST`` integers is refused."""
    usage = f"{flag} must be non-negative integers like 0,1,2 or ranges like 0-4,7; got {text!r}"
    out: list[int] = []
    for part in text.split(","):
        a, sep, b = part.strip().partition("-")
        if not a.isdecimal() or (sep and not b.isdecimal()):
            raise SumodriveError(usage)
        lo, hi = int(a), int(b) if sep else int(a)
        if hi > T.MAX_SEED:
            raise SumodriveError(f"{flag}: {hi} is above {T.MAX_SEED}; give smaller integers")
        if hi < lo:
            raise SumodriveError(f"{flag}: range {part.strip()} runs backwards; write {hi}-{lo}")
        if len(out) + hi - lo + 1 > MAX_LIST:
            raise SumodriveError(f"{flag} {text!r} names more than {MAX_LIST:,} integers; give a shorter list")
        out.extend(range(lo, hi + 1))
    if len(set(out)) != len(out):
        raise SumodriveError(f"{flag} {text!r} names an integer twice; give each once")
    return out


def _table(rows) -> str:
    """A text table of string cells, ``rows[0]`` the header: tabulate's "simple" format (columns two
    spaces apart, a rule of dashes under the header); cells print as given, numbers unparsed."""
    from tabulate import tabulate

    return tabulate(rows[1:], headers=rows[0], tablefmt="simple", disable_numparse=True)


class Parser(argparse.ArgumentParser):
    """argparse, whose refusals are one ``error:`` line (the flag, the problem, where help is)."""

    def error(self, message: str):
        self.exit(2, f"error: {message}; see {self.prog} --help\n")


DEVICE_HELP = "where a checkpoint agent's network runs: cpu, cuda, cuda:N or auto (cuda if available)"


def installed_version() -> str:
    """The installed distribution's version (pyproject.toml's), or ``0+unknown`` from a bare source tree."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("sumodrive")
    except PackageNotFoundError:
        return "0+unknown"


def build_parser() -> argparse.ArgumentParser:
    from sumodrive.harness.agents.base import DEFAULT_AGENT_TIMEOUT_S
    from sumodrive.harness.eval.profiles import SCORING_VERSIONS

    p = Parser(
        prog="sumodrive",
        description="Closed-loop evaluation of vision-based driving policies on SUMO.",
    )
    p.add_argument("--version", action="version", version=f"sumodrive {installed_version()}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    t = sub.add_parser("towns", help="list the towns, or rebuild their networks and scenery")
    t.add_argument("action", nargs="?", choices=["list", "build"], default="list", help="list (default) or build")
    t.add_argument("name", nargs="?", help="town to build (default: all)")
    t.set_defaults(func=_towns)

    s = sub.add_parser("suites", help="list the benchmark suites")
    s.set_defaults(func=_suites)

    r = sub.add_parser("render", help="render the three cameras of one frame to image files")
    r.add_argument("--town", default="town01")
    r.add_argument("--weather", default="ClearNoon")
    r.add_argument("--seed", type=nonnegative_int, default=0)
    r.add_argument("--density", default="busy", help="empty, regular, dense or busy")
    r.add_argument("--warmup", type=T.integer(0, 100_000), default=100, help="traffic steps before the frame")
    r.add_argument("--out", type=T.out_path, default="results/runs/render", help="output folder")
    r.add_argument("--dump-scene", action="store_true", help="also write scene.npz with the rasterized triangles")
    r.add_argument("--export-scene", type=T.file_path, metavar="FILE.glb",
                   help="also write the town and the frame's actors as glTF")  # fmt: skip
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.set_defaults(func=_render)

    e = sub.add_parser("evaluate", help="evaluate an agent on a suite (resumes an interrupted run)")
    e.add_argument("--suite", default="quickstart", help="suite name or YAML path (default: quickstart)")
    e.add_argument(
        "--agent",
        default=None,
        help="expert, brake, a checkpoint path, package.module:Class, or leaderboard:PATH/agent.py[:CONFIG] "
        "(a CARLA Leaderboard agent; default: the shipped policy)",
    )
    e.add_argument("--seeds", help="comma-separated seeds (default: the suite's)")
    e.add_argument("--routes", help="route ids, e.g. 0-4,7 (default: all)")
    e.add_argument("--weathers", help="comma-separated weathers (default: the suite's)")
    e.add_argument("--workers", type=T.WORKERS_OR_INLINE, default=1, help="parallel episodes (0: in this process)")
    e.add_argument("--backend", default="local", choices=["local", "ray"])
    e.add_argument("--ray-address", help="address of an existing Ray cluster (default: a local ray.init())")
    e.add_argument("--scoring", default="lb1", choices=list(SCORING_VERSIONS))
    e.add_argument("--out", type=T.out_path, help="run folder (default: results/runs/<suite>/<agent>/)")
    e.add_argument("--device", default="auto", help=DEVICE_HELP + " (default: auto, cuda where present)")
    e.add_argument("--agent-timeout", type=T.number(0.0, 86400.0, what="seconds (0: no limit)"),
                   default=DEFAULT_AGENT_TIMEOUT_S, metavar="SECONDS",
                   help="wall-clock limit of one agent call: an agent that overruns it ends its episode as 'Failed - "
                        f"Agent call timed out' and the run goes on (default {DEFAULT_AGENT_TIMEOUT_S:g}; 0: none)")
    e.add_argument("--no-sensor-rules", action="store_true",
                   help="run a Leaderboard agent whose sensors() break the Leaderboard's sensor rules (types per "
                        "track, count per type, mounts within 3 m); manifest.json records it")
    e.add_argument("--no-progress", action="store_true", help="no progress bar")
    e.set_defaults(func=_evaluate)

    rp = sub.add_parser("replay", help="re-run one recorded episode: check it, film it, export FCD")
    rp.add_argument("run_dir", help="a run folder written by evaluate")
    rp.add_argument("--episode", required=True, help="ROUTE:WEATHER:SEED, e.g. 0:ClearNoon:0")
    rp.add_argument("--check", action="store_true", help="exit 1 unless the trajectory is bit-identical")
    rp.add_argument("--video", type=T.file_path, help="write an MP4: three cameras above a bird's-eye view")
    rp.add_argument("--fcd", type=T.file_path, help="write SUMO floating-car-data XML (sumo-gui can play it)")
    rp.add_argument("--fps", type=T.number(0.1, 60.0), default=10.0,
                    help="video frames per second, 0.1-60 (default 10)")  # fmt: skip
    rp.add_argument("--scale", type=T.number(0.1, 4.0), default=0.5, help="video size factor, 0.1-4 (default 0.5)")
    rp.add_argument("--device", help=DEVICE_HELP + " (default: the run's, as its manifest.json records)")
    rp.add_argument("--no-progress", action="store_true", help="no progress bars")
    rp.set_defaults(func=_replay)

    rs = sub.add_parser("rescore", help="recompute scores of a run with another scoring version")
    rs.add_argument("run_dir", help="a run folder written by evaluate")
    rs.add_argument("--scoring", required=True, choices=list(SCORING_VERSIONS))
    rs.add_argument("--no-progress", action="store_true", help="no progress bar")
    rs.set_defaults(func=_rescore)

    rep = sub.add_parser("report", help="an HTML page of figures over run folders, several side by side")
    rep.add_argument("run_dirs", nargs="+", metavar="RUN_DIR", help="run folders written by evaluate")
    rep.add_argument("--out", type=T.out_path, default="results/runs/report", help="report folder: index.html and "
                     "report.json (default: results/runs/report)")  # fmt: skip
    rep.add_argument("--labels", help="comma-separated names of the runs (default: their folder names)")
    rep.add_argument("--title", default="sumodrive report", help="the page's title")
    rep.add_argument("--force", action="store_true", help="write into a non-empty --out that holds no report")
    rep.add_argument("--no-progress", action="store_true", help="no progress bar")
    rep.set_defaults(func=_report)
    co = sub.add_parser("collect", help="record expert demonstrations (images, masks' inputs, measurements)")
    co.add_argument("--town", default="town01")
    co.add_argument("--density", default="busy", help="empty, regular, dense or busy")
    co.add_argument("--weathers", default="ClearNoon", help="comma-separated weathers; hours are split evenly")
    co.add_argument("--hours", type=T.HOURS, required=True, help="simulated hours in total (10 frames per second)")
    co.add_argument("--out", type=T.out_path, required=True,
                    help="dataset folder (DATA); re-running resumes, other conditions append")  # fmt: skip
    co.add_argument("--seed", type=nonnegative_int, default=0)
    co.add_argument("--noise-injection", type=T.probability, default=0.0, help="perturbation probability per second")
    co.add_argument("--workers", type=T.WORKERS, default=1, help="episodes in parallel processes (one SUMO each)")
    co.add_argument("--image-size", type=T.integer(16, 1024), default=96,
                    help="camera width = height in px (cpu preset: 96)")  # fmt: skip
    co.add_argument("--max-episode-s", type=T.number(0.1, 86_400.0), default=240.0,
                    help="duration cap of one episode (s)")  # fmt: skip
    co.add_argument("--no-progress", action="store_true", help="no progress bar")
    co.add_argument("--driver", default=None, help="on-policy collection: a policy checkpoint drives, the expert "
                    "labels every frame (DAgger)")  # fmt: skip
    co.add_argument("--beta", type=T.probability, default=0.0, help="with --driver: probability that the expert "
                    "drives a segment instead (1: the expert's own frames)")  # fmt: skip
    co.add_argument("--round", type=T.integer(0, 100_000), default=0, help="on-policy round: names and seeds its "
                    "episodes (0: the expert's data); rounds append to --out")  # fmt: skip
    co.add_argument("--segment-s", type=T.number(0.1, 3600.0), default=2.0,
                    help="with --driver: length of a mixture segment (s)")  # fmt: skip
    co.add_argument("--allow-test-weather", action="store_true", help="collect in a validation or test weather "
                    "(refused by default: policies learn from the four training weathers; the manifest records it)")
    co.set_defaults(func=_collect)

    mk = sub.add_parser("masks", help="figure of RGB | saliency mask M | noisy mask f(M) for a few frames")
    mk.add_argument("data", help="a dataset folder written by collect")
    mk.add_argument("--frame", required=True, help="EPISODE:FRAME, e.g. town01_ClearNoon_busy_s0_e0:40")
    mk.add_argument("--out", type=T.file_path, required=True, help="output PNG")
    mk.add_argument("--n-frames", type=T.integer(1, 100), default=3, help="rows: the frame and the ones after it")
    mk.add_argument("--step", type=T.integer(1, 100_000), default=10, help="frames between rows")
    mk.add_argument("--no-progress", action="store_true", help="no progress bar")
    mk.set_defaults(func=_masks)

    tr = sub.add_parser("train", help="train CIL++ (or a variant) on a collection; re-running resumes")
    tr.add_argument("--data", required=True, help="a dataset folder written by collect")
    tr.add_argument("--preset", default="cpu", choices=["paper", "cpu"])
    tr.add_argument("--method", default="cilpp", choices=["cilpp", "att-loss", "soft-mask", "hard-mask"])
    tr.add_argument("--att-weight", type=T.weight, help="attention-loss weight (default: the preset's, 10)")
    tr.add_argument("--hours", type=T.HOURS, help="train on a seeded random subset of about this many hours")
    tr.add_argument("--weathers", help="comma-separated weathers to train on (default: all)")
    tr.add_argument("--noisy-masks", action="store_true", help="masks/targets from f(M) instead of M")
    tr.add_argument("--epochs", type=T.EPOCHS, help="total epochs (default: the preset's)")
    tr.add_argument("--batch-size", type=T.BATCH, help="samples per step (default: the preset's)")
    tr.add_argument("--frame-stride", type=T.STRIDE, help="use every n-th frame per epoch (default: the preset's)")
    tr.add_argument(
        "--standstill-keep",
        type=T.fraction,
        help="fraction of standing-and-braking frames kept per epoch (default: the preset's)",
    )
    tr.add_argument("--speed-weight", type=T.weight, help="weight of an auxiliary speed-from-images loss (CILRS; "
                    "0: none; default: the preset's)")  # fmt: skip
    tr.add_argument("--balance-bins", action="store_true", help="draw each epoch's frames balanced over "
                    "(speed, accelerating) bins instead of thinning the waits alone")  # fmt: skip
    tr.add_argument("--precision", choices=["fp32", "bf16"], help="the training forward's precision (bf16: autocast; "
                    "default: the preset's)")  # fmt: skip
    tr.add_argument("--attention-fp32", choices=["block", "core"], help="under bf16: what of each attention block "
                    "stays fp32, the whole block or only its scores/softmax/weighted sum (default: the preset's)")
    tr.add_argument("--augment", action="store_true", default=None, help="photometric augmentation of the training "
                    "images (model/augment.py; default: the preset's)")  # fmt: skip
    tr.add_argument("--aux-weight", type=T.weight, help="weight of auxiliary segmentation + depth losses on the "
                    "backbone's features (0: none; default: the preset's)")  # fmt: skip
    tr.add_argument("--allow-test-weather", action="store_true", help="train on episodes of a validation or test "
                    "weather (refused by default; the checkpoint records it)")  # fmt: skip
    tr.add_argument("--seed", type=nonnegative_int, default=0)
    tr.add_argument("--out", type=T.out_path, help="run folder (default: results/runs/train/<method>)")
    tr.add_argument("--backbone-weights", help="backbone weights to start from: a sumodrive pretrain folder (its "
                    "backbone.pt), or a torchvision ResNet .pth of the preset's depth and width")  # fmt: skip
    tr.add_argument("--init-from", type=T.file_path, help="a policy checkpoint of the same preset and method "
                    "whose weights the network starts from (a DAgger round warm-started from the last)")
    tr.add_argument("--mask-predictor", help="train-masks checkpoint stored in a soft/hard-mask policy")
    tr.add_argument("--allow-appearance-mismatch", action="store_true", help="train on data of another renderer")
    tr.add_argument("--loader-workers", type=T.LOADER_WORKERS, default=0, help="DataLoader worker processes")
    tr.add_argument("--threads", type=T.THREADS,
                    help="torch CPU threads (default: one per core; 1 is faster on busy cores)")  # fmt: skip
    tr.add_argument(
        "--device",
        default="auto",
        help="where the model and batches go: cpu, cuda, cuda:N or auto "
        "(cuda if available; under torchrun, cuda means each rank's LOCAL_RANK GPU) (default: auto)",
    )
    tr.add_argument("--no-progress", action="store_true", help="no progress bar")
    tr.set_defaults(func=_train)

    pt = sub.add_parser("pretrain", help="pretrain the policy's backbone on segmentation and depth of collected "
                        "frames (the stand-in for ImageNet weights); re-running resumes")  # fmt: skip
    pt.add_argument("--data", required=True, help="comma-separated dataset folders written by collect (pooled)")
    pt.add_argument("--out", type=T.out_path, required=True,
                    help="output folder (backbone.pt, last.pt, pretrain.json, metrics.csv)")  # fmt: skip
    pt.add_argument("--preset", default="cpu", choices=["paper", "cpu"], help="whose backbone (default: cpu)")
    pt.add_argument("--towns", default="town01", help="comma-separated towns whose episodes go in (default: town01)")
    pt.add_argument("--epochs", type=T.EPOCHS, default=8)
    pt.add_argument("--lr", type=T.number(0.0, 10.0, lo_open=True), default=1e-3,
                    help="AdamW learning rate, cosine to 5 %% of it")  # fmt: skip
    pt.add_argument("--batch-size", type=T.BATCH, default=32, help="samples (of three cameras) per step")
    pt.add_argument("--frame-stride", type=T.STRIDE, default=3, help="every n-th frame per epoch (the offset moves)")
    pt.add_argument("--standstill-keep", type=T.fraction, default=0.2, help="share of standing frames kept per epoch")
    pt.add_argument("--no-augment", action="store_true", help="without the photometric augmentation")
    pt.add_argument("--allow-test-weather", action="store_true", help="also episodes of validation or test weathers "
                    "(refused by default; pretrain.json records it)")  # fmt: skip
    pt.add_argument("--seed", type=nonnegative_int, default=0)
    pt.add_argument("--loader-workers", type=T.LOADER_WORKERS, default=0, help="DataLoader worker processes")
    pt.add_argument("--threads", type=T.THREADS, help="torch CPU threads")
    pt.add_argument("--no-progress", action="store_true", help="no progress bar")
    pt.set_defaults(func=_pretrain)

    tm = sub.add_parser("train-masks", help="train the U2-Net mask predictor of the soft/hard-mask baselines")
    tm.add_argument("--data", required=True, help="a dataset folder written by collect")
    tm.add_argument("--out", type=T.out_path, required=True, help="output folder (best.pt, last.pt, metrics.csv)")
    tm.add_argument("--preset", default="cpu", choices=["paper", "cpu"], help="image size, stride and batch")
    tm.add_argument("--epochs", type=T.EPOCHS, default=10)
    tm.add_argument("--width", type=T.integer(1, 256), default=8, help="U2-Net base width")
    tm.add_argument("--seed", type=nonnegative_int, default=0)
    tm.add_argument("--no-progress", action="store_true", help="no progress bar")
    tm.set_defaults(func=_train_masks)

    sd = sub.add_parser("study", help="a grid of cells (method, hours, weathers, λ, seed, recipe), each collect -> "
                        "train -> evaluate, then study.csv and the figures; re-running resumes")  # fmt: skip
    sd.add_argument("spec", help="the study spec, a YAML file (README: sumodrive study)")
    sd.add_argument("--workers", type=T.integer(0, 64, what="a non-negative integer (0: in this process)"), default=1,
                    help="cells at once, each in a process of its own (0: in this process; default 1)")  # fmt: skip
    sd.add_argument("--backend", choices=["local", "ray"], default="local", help="cells on local processes or as Ray "
                    "tasks (default local)")  # fmt: skip
    sd.add_argument("--ray-address", help="with --backend ray: the cluster's address (default: a local one)")
    sd.add_argument("--plan", action="store_true", help="print the cells and what each has done; run nothing")
    sd.add_argument("--no-progress", action="store_true", help="no progress bars")
    sd.set_defaults(func=_study)

    at = sub.add_parser("attention", help="figure of a checkpoint's last-layer attention on the three cameras")
    at.add_argument("checkpoint", help="a checkpoint written by train")
    at.add_argument("--data", required=True, help="a dataset folder written by collect")
    at.add_argument("--frame", required=True, help="EPISODE:FRAME, e.g. town01_ClearNoon_busy_s0_e0:40")
    at.add_argument("--out", type=T.file_path, required=True, help="output PNG")
    at.add_argument("--no-progress", action="store_true", help="no progress bar (of the episode's cache build)")
    at.set_defaults(func=_attention)
    return p


def main(argv: list[str] | None = None) -> int:
    """Run one command: its exit status (0; 1 where a command says so: failed episodes, a replay
    mismatch; 2 for bad input or an unusable environment; 130 on SIGINT, 143 on SIGTERM)."""
    for stream in (sys.stdout, sys.stderr):  # a path of bytes that are no UTF-8 prints escaped, not a traceback
        if callable(getattr(stream, "reconfigure", None)):
            stream.reconfigure(errors="backslashreplace")
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help (0) or a refused flag (2), already printed
        return int(exc.code or 0)
    args.argv = list(sys.argv[1:] if argv is None else argv)  # what the report page records
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    from sumodrive.harness.core.workers import Terminated, terminate_on_sigterm

    try:
        with terminate_on_sigterm():
            return int(args.func(args) or 0)
    except BaseException as exc:  # noqa: BLE001 - every way out is named below, the rest re-raised
        stop = _stopped_by(exc, (KeyboardInterrupt, Terminated))
        if isinstance(stop, KeyboardInterrupt):
            print("interrupted (what was recorded is kept; the same command again resumes)", file=sys.stderr)
            return 130
        if isinstance(stop, Terminated):
            print("terminated (what was recorded is kept; the same command again resumes)", file=sys.stderr)
            return 143
        if isinstance(exc, SumodriveError):
            return _refuse(str(exc))
        if isinstance(exc, OSError):  # a full disk, a read-only folder, a name too long, ...: here or in a worker
            return _refuse(os_error_line(exc))
        if isinstance(exc, Exception):
            from pydantic import ValidationError

            if isinstance(exc, ValidationError):
                errors = exc.errors(include_url=False)
                first = errors[0]
                place = ".".join(str(p) for p in first["loc"]) or exc.title
                return _refuse(f"{exc.title}: {place}: {first['msg']}; fix that value")
        raise


def _stopped_by(exc: BaseException, signals: tuple[type[BaseException], ...]) -> BaseException | None:
    """The signal's exception (Ctrl-C, ``kill``) that ``exc`` is or was raised while handling: an
    error that a library raises while a signal unwinds it (a half-written zip's ``__exit__``, a data
    loader that sees its worker die of the same signal) is the stop, not an error of its own."""
    seen: set[int] = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, signals):
            return exc
        seen.add(id(exc))
        exc = exc.__context__
    return None


def _refuse(message: str) -> int:
    print(f"error: {' '.join(message.split())}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())

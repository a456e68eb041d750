"""The ``sumodrive`` command: parse, validate, call one function per subcommand.

Heavy imports (libsumo, numba, torch) happen inside the subcommand that needs them. A
``SumodriveError`` becomes a one-line ``error: ...`` on stderr and exit status 2, with no traceback.
"""

from __future__ import annotations

import argparse
import sys

from harness.errors import SumodriveError


def _towns(args) -> int:
    from harness.towns import TOWN_NAMES, build_town

    if args.action == "build":
        names = [args.name] if args.name else list(TOWN_NAMES)
        for n in names:
            if n not in TOWN_NAMES:
                raise SumodriveError(f"unknown town {n!r}; valid towns: {', '.join(TOWN_NAMES)}")
        for n in names:
            path = build_town(n)
            print(f"built {n}: {path}")
        return 0
    from harness.towninfo import town_table

    print(town_table())
    return 0


def _suites(args) -> int:
    from harness.config import load_suite, suite_names

    rows = [("suite", "town", "protocol", "routes", "density", "weathers")]
    for name in suite_names():
        s = load_suite(name)
        rows.append((name, s.town, s.protocol, str(len(s.routes)), s.density, ",".join(s.weathers)))
    print(_table(rows))
    return 0


def _render(args) -> int:
    from harness.config import get_weather, load_weathers
    from harness.towns import TOWN_NAMES

    if args.town not in TOWN_NAMES:
        raise SumodriveError(f"unknown town {args.town!r}; valid towns: {', '.join(TOWN_NAMES)}")
    if args.weather not in load_weathers():
        get_weather(args.weather)  # raises with the list of valid names
    from harness.render_tool import render_to_folder

    paths = render_to_folder(
        args.town, args.weather, args.seed, args.density, args.warmup, args.out, dump_scene=args.dump_scene
    )
    print(f"wrote {len(paths)} files to {args.out}")
    return 0


def _evaluate(args) -> int:
    from harness.evaluate_basic import evaluate_basic

    seeds = _int_list(args.seeds, "--seeds") if args.seeds else None
    routes = _int_list(args.routes, "--routes") if args.routes else None
    weathers = args.weathers.split(",") if args.weathers else None
    results = evaluate_basic(
        args.suite, args.agent, seeds, routes=routes, weathers=weathers, scoring=args.scoring
    )
    return 0 if results else 1


def _collect(args) -> int:
    from pathlib import Path

    from harness.collect import CollectConfig, collect

    weathers = tuple(w.strip() for w in args.weathers.split(",") if w.strip())
    config = CollectConfig(
        town=args.town, density=args.density, weathers=weathers, hours=args.hours, out=Path(args.out),
        seed=args.seed, noise_injection=args.noise_injection, workers=args.workers,
        image_size_px=args.image_size, max_episode_s=args.max_episode_s, progress=not args.no_progress,
    )  # fmt: skip
    m = collect(config)
    print(f"{args.out}: {m['episodes']} episodes, {m['frames']} frames, {m['hours']:.4f} h")
    return 0


def _masks(args) -> int:
    from model.maskfig import mask_figure

    path = mask_figure(args.data, args.frame, args.out, n_frames=args.n_frames, step=args.step)
    print(f"wrote {path}")
    return 0


def _int_list(text: str, flag: str) -> list[int]:
    """Parse '0,1,2' or '0-4,7' into a list of integers."""
    out: list[int] = []
    try:
        for part in text.split(","):
            if "-" in part:
                a, b = part.split("-", 1)
                out.extend(range(int(a), int(b) + 1))
            elif part.strip():
                out.append(int(part))
    except ValueError:
        raise SumodriveError(
            f"{flag} must be integers like 0,1,2 or ranges like 0-4,7; got {text!r}"
        ) from None
    return out


def _table(rows) -> str:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in rows)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="sumodrive",
        description="Closed-loop evaluation of vision-based driving policies on SUMO.",
    )
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    t = sub.add_parser("towns", help="list the towns, or rebuild their networks and scenery")
    t.add_argument(
        "action", nargs="?", choices=["list", "build"], default="list", help="list (default) or build"
    )
    t.add_argument("name", nargs="?", help="town to build (default: all)")
    t.set_defaults(func=_towns)

    s = sub.add_parser("suites", help="list the benchmark suites")
    s.set_defaults(func=_suites)

    r = sub.add_parser("render", help="render the three cameras of one frame to image files")
    r.add_argument("--town", default="town01")
    r.add_argument("--weather", default="ClearNoon")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--density", default="busy", help="empty, regular, dense or busy")
    r.add_argument("--warmup", type=int, default=100, help="traffic steps before the frame")
    r.add_argument("--out", default="results/runs/render", help="output folder")
    r.add_argument(
        "--dump-scene", action="store_true", help="also write scene.npz with the rasterized triangles"
    )
    r.set_defaults(func=_render)

    e = sub.add_parser("evaluate", help="evaluate an agent on a suite")
    e.add_argument("--suite", default="quickstart")
    e.add_argument(
        "--agent", default="expert", help="expert, brake, a checkpoint path, or package.module:Class"
    )
    e.add_argument("--seeds", help="comma-separated seeds (default: the suite's)")
    e.add_argument("--routes", help="route ids, e.g. 0-4,7 (default: all)")
    e.add_argument("--weathers", help="comma-separated weathers (default: the suite's)")
    e.add_argument("--scoring", default="lb1", choices=["lb1", "lb2", "lb21"])
    e.set_defaults(func=_evaluate)
    co = sub.add_parser("collect", help="record expert demonstrations (images, masks' inputs, measurements)")
    co.add_argument("--town", default="town01")
    co.add_argument("--density", default="busy", help="empty, regular, dense or busy")
    co.add_argument("--weathers", default="ClearNoon", help="comma-separated weathers; hours are split evenly")
    co.add_argument("--hours", type=float, required=True, help="simulated hours in total (10 frames per second)")
    co.add_argument("--out", required=True, help="dataset folder (DATA); re-running resumes, other conditions append")
    co.add_argument("--seed", type=int, default=0)
    co.add_argument("--noise-injection", type=float, default=0.0, help="perturbation probability per second")
    co.add_argument("--workers", type=int, default=1, help="episodes in parallel processes (one SUMO each)")
    co.add_argument("--image-size", type=int, default=96, help="camera width = height in px (cpu preset: 96)")
    co.add_argument("--max-episode-s", type=float, default=240.0, help="duration cap of one episode (s)")
    co.add_argument("--no-progress", action="store_true", help="no progress bar")
    co.set_defaults(func=_collect)

    mk = sub.add_parser("masks", help="figure of RGB | saliency mask M | noisy mask f(M) for a few frames")
    mk.add_argument("data", help="a dataset folder written by collect")
    mk.add_argument("--frame", required=True, help="EPISODE:FRAME, e.g. town01_ClearNoon_busy_s0_e0:40")
    mk.add_argument("--out", required=True, help="output PNG")
    mk.add_argument("--n-frames", type=int, default=3, help="rows: the frame and the ones after it")
    mk.add_argument("--step", type=int, default=10, help="frames between rows")
    mk.set_defaults(func=_masks)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except SumodriveError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())

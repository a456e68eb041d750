"""Soak: many episodes in a row in long-lived worker processes -- memory, file handles, processes.

    python benchmarks/soak.py [--episodes 1000] [--workers 2] [--steps 200] [--agent CKPT]

Each worker process builds the agent once and then drives episodes one after another, as
``evaluate``'s pool workers do: the quickstart routes in turn (seed = episode number), each cut at
``--steps`` steps, with the agent's cameras rendered (the shipped policy by default), each agent
call under ``evaluate``'s default time limit (its helper thread, as in ``evaluate``). Sampled per
worker after every episode: resident memory (``/proc/self/statm``) and open file descriptors
(``/proc/self/fd``); in the main process, the processes of its group before and after. Printed: per
worker RSS at the start (after its first episode), middle and end, its growth from the first to the
last tenth of the run, open handles, wall time; last line a JSON object with ``metric``
``rss_growth_mb`` (the largest worker's growth), ``value``, ``unit``, ``baseline`` (its RSS after the
first tenth) and ``ratio`` (last tenth / first tenth).
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sumodrive.harness.runs.agents import SHIPPED_POLICY as SHIPPED  # noqa: E402


def _rss_mb() -> float:
    pages = int(Path("/proc/self/statm").read_text().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


def _worker(index: int, episodes: list[int], steps: int, agent_spec: str, out) -> None:
    from sumodrive.harness.agents.base import DEFAULT_AGENT_TIMEOUT_S
    from sumodrive.harness.core.config import load_suite
    from sumodrive.harness.core.threads import single_thread
    from sumodrive.harness.eval.episode import run_episode
    from sumodrive.harness.runs.agents import resolve_agent
    from sumodrive.render.renderer import renderer_for

    single_thread()
    suite = load_suite("quickstart")
    agent = resolve_agent(agent_spec)
    single_thread()
    renderer = renderer_for(suite.town) if agent.sensors().cameras else None
    for i in episodes:
        res = run_episode(suite, i % len(suite.routes), suite.weathers[0], i, agent, renderer=renderer,
                          max_steps=steps, record=False, agent_timeout_s=DEFAULT_AGENT_TIMEOUT_S)  # fmt: skip
        out.put((index, i, res.steps, _rss_mb(), len(os.listdir("/proc/self/fd")), time.perf_counter()))
    out.put((index, None, 0, _rss_mb(), len(os.listdir("/proc/self/fd")), time.perf_counter()))


def _group_size() -> int:
    pgid = os.getpgid(0)
    n = 0
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        n += int(fields[2]) == pgid and fields[0] != "Z"
    return n


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--steps", type=int, default=200, help="steps per episode")
    parser.add_argument("--agent", default=str(SHIPPED), help="agent spec (default: the shipped policy)")
    args = parser.parse_args()
    ctx = mp.get_context("spawn")
    out = ctx.Queue()
    before = _group_size()
    t0 = time.perf_counter()
    procs = [ctx.Process(target=_worker, args=(w, list(range(w, args.episodes, args.workers)), args.steps, args.agent,
                                                out)) for w in range(args.workers)]  # fmt: skip
    for p in procs:
        p.start()
    samples: dict[int, list[tuple[float, int]]] = {w: [] for w in range(args.workers)}
    finals: dict[int, tuple[float, int]] = {}
    done_steps = 0
    while len(finals) < args.workers:
        w, i, n, rss, fds, _t = out.get()
        if i is None:
            finals[w] = (rss, fds)
            continue
        samples[w].append((rss, fds))
        done_steps += n
        total = sum(len(s) for s in samples.values())
        if total % 50 == 0:
            print(f"{total} episodes, {time.perf_counter() - t0:.0f} s, RSS "
                  + " / ".join(f"{s[-1][0]:.0f}" for s in samples.values() if s) + " MB", flush=True)  # fmt: skip
    for p in procs:
        p.join()
    wall = time.perf_counter() - t0
    after = _group_size()
    print(f"{args.episodes} episodes of {args.steps} steps ({done_steps} steps) on {args.workers} workers "
          f"in {wall:.0f} s; processes in the group before {before}, after {after}")  # fmt: skip
    growth, base, last = [], [], []
    for w, s in samples.items():
        k = max(1, len(s) // 10)
        first_tenth, last_tenth = statistics.median(r for r, _ in s[:k]), statistics.median(r for r, _ in s[-k:])
        growth.append(last_tenth - first_tenth)
        base.append(first_tenth)
        last.append(last_tenth)
        print(f"worker {w}: {len(s)} episodes; RSS start {s[0][0]:.1f} MB, middle {s[len(s) // 2][0]:.1f}, "
              f"end {s[-1][0]:.1f}; first tenth {first_tenth:.1f} -> last tenth {last_tenth:.1f} MB "
              f"({last_tenth - first_tenth:+.1f}); open fds start {s[0][1]}, end {s[-1][1]}")  # fmt: skip
    worst = max(range(len(growth)), key=lambda j: growth[j])
    print(json.dumps({"metric": "rss_growth_mb", "value": round(growth[worst], 2), "unit": "MB",
                      "baseline": round(base[worst], 2), "ratio": round(last[worst] / base[worst], 4),
                      "episodes": args.episodes, "wall_s": round(wall, 1),
                      "leaked_processes": after - before}))  # fmt: skip


if __name__ == "__main__":
    main()

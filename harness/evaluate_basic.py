"""A first, sequential evaluation: every (route, weather, seed) of a suite, one after another.

Temporary: the runner replaces it with parallel, resumable runs and CSV outputs. Run as
``python -m harness.evaluate_basic SUITE [--agent expert] [--seeds 0 1 2] [--routes 0 3]
[--weathers WetSunset] [--one-weather-per-seed]``; it prints one row per episode and SR / DS.
"""

from __future__ import annotations

import argparse
import logging

import numpy as np
import pandas as pd

from harness.agents import DEFAULT_AGENT, resolve_agent
from harness.config import load_suite
from harness.episode import EpisodeResult, run_episode
from harness.scoring import aggregate_per_seed, summarise

log = logging.getLogger(__name__)


def evaluate_basic(
    suite_name: str,
    agent_spec: str = DEFAULT_AGENT,
    seeds=(0, 1, 2),
    routes=None,
    weathers=None,
    scoring: str = "lb1",
    one_weather_per_seed: bool = False,
    echo=print,
) -> list[EpisodeResult]:
    """Run the episodes in the results' order (route, weather in suite order, seed) and print
    per-episode rows and the per-seed mean / std of SR and DS. ``one_weather_per_seed`` runs only
    the ``seed % n``-th weather for each seed (weathers do not change traffic: quick iterations)."""
    suite = load_suite(suite_name)
    agent = resolve_agent(agent_spec)
    route_ids = range(len(suite.routes)) if routes is None else routes
    weather_list = suite.weathers if weathers is None else tuple(weathers)
    results = []
    for route_id in route_ids:
        for wi, weather in enumerate(weather_list):
            for seed in seeds:
                if one_weather_per_seed and wi != seed % len(weather_list):
                    continue
                r = run_episode(suite, route_id, weather, seed, agent, scoring=scoring, record=False)
                results.append(r)
                infractions = ",".join(f"{k}={v}" for k, v in r.counts.items() if v)
                echo(
                    f"route {route_id:2d} {weather:14s} seed {seed} {r.status:26s} RC {r.route_completion:6.1f} "
                    f"DS {r.driving_score:6.1f} {r.route_length_m:6.0f} m {r.duration_game_s:6.1f} s "
                    f"{infractions}"
                )
    summary = summarise(aggregate_per_seed(pd.DataFrame(
        [{"seed": r.seed, "success": r.success, "ds": r.driving_score, "rc": r.route_completion,
          "is": r.infraction_score} for r in results]
    )))  # fmt: skip
    sr, ds = summary.loc["SR"], summary.loc["DS"]
    echo(
        f"{suite.name} agent={agent_spec} episodes={len(results)} "
        f"SR {sr['mean']:.1f} +- {np.nan_to_num(sr['std']):.1f}  DS {ds['mean']:.1f} +- {np.nan_to_num(ds['std']):.1f}"
    )
    return results


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("suite")
    ap.add_argument("--agent", default=DEFAULT_AGENT)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--routes", type=int, nargs="+")
    ap.add_argument("--weathers", nargs="+")
    ap.add_argument("--scoring", default="lb1")
    ap.add_argument("--one-weather-per-seed", action="store_true")
    a = ap.parse_args(argv)
    logging.basicConfig(level=logging.WARNING)
    evaluate_basic(a.suite, a.agent, a.seeds, a.routes, a.weathers, a.scoring, a.one_weather_per_seed)


if __name__ == "__main__":
    main()

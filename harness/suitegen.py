"""``python -m sumodrive.harness.suitegen``: regenerate every suite file (the name each suite file's header
gives). The routes come from ``harness.maps.suitegen``; the scenario suites add to the routes of
``leaderboard-town05`` and of the town02 NoCrash suites the scenarios that fit each route
(``harness.eval.scenarios.place_scenarios``)."""

from __future__ import annotations

from pathlib import Path

import yaml

from sumodrive.harness.eval.scenarios import place_scenarios
from sumodrive.harness.maps.mapinfo import plan_route
from sumodrive.harness.maps.suitegen import NEW_WEATHERS, generate_all, write_suite
from sumodrive.sumo_scenarios import SUITES_DIR

SCENARIO_SUITES = {
    # name: (routes of, what changes)
    "leaderboard-town05-scenarios": ("leaderboard-town05", {
        "description": "leaderboard-town05's routes with the Leaderboard's route scenarios where they fit",
    }),
    "nocrash-town02-scenarios-newweather": ("nocrash-town02-regular-newweather", {
        "description": "The town02 NoCrash routes, regular traffic, new weathers, with route scenarios where they fit",
        "weathers": list(NEW_WEATHERS),
    }),
}  # fmt: skip


def scenario_suites(folder: Path = SUITES_DIR) -> list[Path]:
    written = []
    for name, (base, changes) in SCENARIO_SUITES.items():
        body = yaml.safe_load((folder / f"{base}.yaml").read_text())
        counts: dict[str, int] = {}
        routes = []
        for r in body["routes"]:
            start, goal = r["start"], r["goal"]
            route = plan_route(body["town"], start["lane"], start["pos_m"], goal["lane"], goal["pos_m"])
            specs = place_scenarios(body["town"], route, counts)
            scen = [{"type": s.type, "trigger_m": s.trigger_m, **({"side": s.side} if s.side else {})} for s in specs]
            routes.append({**r, "scenarios": scen})
        written.append(write_suite(name, {**body, **changes, "routes": routes}, folder))
    return written


def main() -> None:
    for p in generate_all() + scenario_suites():
        print(p)


if __name__ == "__main__":
    main()

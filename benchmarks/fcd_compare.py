"""The FCD that ``sumodrive replay --fcd`` writes against SUMO's own ``--fcd-output`` of the same
replay: one expert episode is evaluated, then replayed once with SUMO started with
``--fcd-output`` as well, and the two files are compared record by record at equal times.

Usage: python benchmarks/fcd_compare.py [--suite leaderboard-town05-scenarios] [--route 0]
    [--weather WetSunset] [--seed 0] [--keep DIR]

Not a speed figure: why the harness writes FCD itself. Vehicles (the ego included) come out the
same; SUMO's file lacks the scripted actors of a route's scenarios (SUMO does not know them) and
has SUMO's own person positions, where the harness keeps people on their walking areas (what is
rendered and collided with).

The last line is a JSON object: {"metric": "fcd_vehicle_records_equal_pct", "value" (% of the
harness's vehicle records equal to SUMO's: x, y, speed, angle as a direction), "unit": "%", "baseline": 100.0,
"ratio", "person_records_equal_pct", "records_only_in_harness" (by kind), "records_only_in_sumo",
"timesteps_harness", "timesteps_sumo", "replay_matches_record"}.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

FIELDS = ("x", "y", "angle", "speed")


def read_fcd(path: Path) -> dict[str, dict[tuple[str, str], dict[str, str]]]:
    """{time: {(tag, id): attributes}} of an FCD file."""
    return {ts.get("time"): {(c.tag, c.get("id")): dict(c.attrib) for c in ts} for ts in ET.parse(path).getroot()}


def same_record(ours: dict[str, str], sumos: dict[str, str]) -> bool:
    """x, y and speed as written; the angle as a direction (SUMO writes 360.00 where we write 0.00)."""
    return (
        all(ours[f] == sumos[f] for f in ("x", "y", "speed"))
        and float(ours["angle"]) % 360 == float(sumos["angle"]) % 360
    )


def replay_both(run_dir: Path, key, ours: Path, sumos: Path) -> bool:
    """Replay ``key`` writing our FCD to ``ours`` while SUMO writes its own to ``sumos``; whether the
    replay still matches the record (SUMO's output must not change the episode)."""
    import libsumo

    from sumodrive.harness.runs.replay import replay

    start = libsumo.start

    def start_with_fcd(args, *rest, **kw):
        return start([*args, "--fcd-output", str(sumos)], *rest, **kw)

    libsumo.start = start_with_fcd  # World.start calls libsumo.start
    try:
        res = replay(run_dir, key, fcd=ours)
    finally:
        libsumo.start = start
    return res.recorded_sha256 == res.replayed_sha256


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="leaderboard-town05-scenarios")
    ap.add_argument("--route", type=int, default=0)
    ap.add_argument("--weather", default="WetSunset")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--keep", help="folder to keep the run and both FCD files in (default: a temporary one)")
    args = ap.parse_args()

    from sumodrive.harness.runs.results import EpisodeKey
    from sumodrive.harness.runs.runner import RunConfig, evaluate

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(args.keep or tmp)
        folder.mkdir(parents=True, exist_ok=True)
        run_dir = folder / "run"
        evaluate(RunConfig(suite=args.suite, agent="expert", seeds=(args.seed,), routes=(args.route,),
                           weathers=(args.weather,), out=run_dir, workers=0, progress=False))  # fmt: skip
        key = EpisodeKey(args.route, args.weather, args.seed)
        ours, sumos = folder / "sumodrive.fcd.xml", folder / "sumo.fcd.xml"
        matches = replay_both(run_dir, key, ours, sumos)
        o, s = read_fcd(ours), read_fcd(sumos)

    equal, total, only_ours, only_sumo = Counter(), Counter(), Counter(), 0
    for t, records in o.items():
        theirs = s.get(t, {})
        for k, rec in records.items():
            if k not in theirs:
                only_ours[f"{k[0]}:{k[1]}"] += 1
                continue
            total[k[0]] += 1
            equal[k[0]] += same_record(rec, theirs[k])
        only_sumo += sum(k not in records for k in theirs)
    pct = {kind: 100.0 * equal[kind] / total[kind] if total[kind] else 100.0 for kind in ("vehicle", "person")}
    attrs = sorted({a for r in s.values() for rec in r.values() for a in rec} - {"id"} - set(FIELDS) - {"type"})
    print(f"{args.suite} route {args.route} {args.weather} seed {args.seed}, expert: {len(o)} timesteps in ours, "
          f"{len(s)} in SUMO's (it also writes the state after the last step); replay matches the record with "
          f"SUMO's output on: {matches}")  # fmt: skip
    print(f"vehicle records (ego included) equal in {', '.join(FIELDS)}: {equal['vehicle']}/{total['vehicle']} "
          f"({pct['vehicle']:.2f} %)")  # fmt: skip
    print(f"person records equal: {equal['person']}/{total['person']} ({pct['person']:.2f} %): the harness keeps "
          "people on their walking areas")  # fmt: skip
    print(f"records only in ours: {sum(only_ours.values())} ({dict(only_ours) or 'none'}); only in SUMO's: {only_sumo}")
    print(f"attributes only SUMO writes: {', '.join(attrs)}")
    print(json.dumps({"metric": "fcd_vehicle_records_equal_pct", "value": round(pct["vehicle"], 3), "unit": "%",
                      "baseline": 100.0, "ratio": round(pct["vehicle"] / 100.0, 5),
                      "person_records_equal_pct": round(pct["person"], 3),
                      "records_only_in_harness": dict(only_ours), "records_only_in_sumo": only_sumo,
                      "timesteps_harness": len(o), "timesteps_sumo": len(s),
                      "replay_matches_record": matches}))  # fmt: skip


if __name__ == "__main__":
    main()

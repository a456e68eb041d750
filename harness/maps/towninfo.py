"""Facts about each town, measured from its built network: size, junctions, lights, stop signs."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from tabulate import tabulate

from sumodrive.harness.maps.mapinfo import load_map
from sumodrive.harness.maps.towns import TOWN_NAMES, layout


@dataclass(frozen=True)
class TownFacts:
    name: str
    width_m: float
    height_m: float
    junctions: int  # nodes where three or more streets meet
    t_junctions: int
    crossroads: int
    traffic_lights: int
    stop_signs: int  # junctions with stop signs
    lanes_per_direction: tuple[int, int]  # (min, max) over the streets
    crossings: int
    sidewalk_km: float
    drivable_km: float
    description: str


def town_facts(name: str) -> TownFacts:
    m = load_map(name)
    drive = m.drivable_lanes()
    pts = np.vstack([ln.shape for ln in drive])
    junctions = [j for j in m.junctions if j.n_roads >= 3]
    per_edge: dict[str, int] = {}
    for ln in drive:
        per_edge[ln.edge] = per_edge.get(ln.edge, 0) + 1
    lay = layout(name)
    street_edges = {f"{s.a}_{s.b}" for s in lay.streets if s.kind != "ramp"}
    counts = [c for e, c in per_edge.items() if e in street_edges] or list(per_edge.values())
    return TownFacts(
        name=name,
        width_m=float(np.ptp(pts[:, 0])),
        height_m=float(np.ptp(pts[:, 1])),
        junctions=len(junctions),
        t_junctions=sum(j.n_roads == 3 for j in junctions),
        crossroads=sum(j.n_roads >= 4 for j in junctions),
        traffic_lights=sum(j.type == "traffic_light" for j in junctions),
        stop_signs=sum(j.type in ("allway_stop", "priority_stop") for j in junctions),
        lanes_per_direction=(min(counts), max(counts)),
        crossings=sum(ln.kind == "crossing" for ln in m.lanes),
        sidewalk_km=sum(ln.length_m for ln in m.lanes if ln.kind == "sidewalk" and not ln.internal) / 1000.0,
        drivable_km=sum(ln.length_m for ln in drive) / 1000.0,
        description=lay.description,
    )


def town_table() -> str:
    """The facts of every town as a text table (tabulate's "simple" format, as the CLI's other tables)."""
    rows = [("town", "size", "junctions", "T/cross", "lights", "stop signs", "lanes", "crossings", "lane km")]
    for name in TOWN_NAMES:
        f = town_facts(name)
        lanes = (
            f"{f.lanes_per_direction[0]}"
            if f.lanes_per_direction[0] == f.lanes_per_direction[1]
            else (f"{f.lanes_per_direction[0]}-{f.lanes_per_direction[1]}")
        )
        rows.append(
            (
                name,
                f"{f.width_m:.0f} x {f.height_m:.0f} m",
                str(f.junctions),
                f"{f.t_junctions}/{f.crossroads}",
                str(f.traffic_lights),
                str(f.stop_signs),
                lanes,
                str(f.crossings),
                f"{f.drivable_km:.1f}",
            )
        )
    return tabulate(rows[1:], headers=rows[0], tablefmt="simple", disable_numparse=True)

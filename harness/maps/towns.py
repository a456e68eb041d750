"""The towns: plain-XML network sources, their netconvert build, and the generated scenery.

Each town is described here as a small layout (nodes, streets, junction types). ``write_sources``
turns a layout into ``<town>.nod.xml`` / ``<town>.edg.xml``; ``build_town`` runs netconvert on them
and then generates ``scenery.json`` (buildings, trees, poles, signs, traffic-light poles)
deterministically from the built network. Everything is a pure function of the layout, so a rebuild
gives identical files (apart from netconvert's header comment, which records time and paths).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from sumodrive.harness.core.atomic import atomic_write_text
from sumodrive.harness.core.config import TOWN_NAMES
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.sumo_scenarios import TOWNS_DIR

LANE_WIDTH_M = 3.5
SIDEWALK_WIDTH_M = 2.5


@dataclass(frozen=True)
class Street:
    """A two-way (or one-way) street between two nodes."""

    a: str
    b: str
    lanes: int = 1  # lanes per direction
    speed_mps: float = 8.33
    priority: int = 2
    one_way: bool = False
    kind: str = "street"  # street | arterial | ring | ramp
    shape: tuple[tuple[float, float], ...] = ()  # intermediate points, a -> b


@dataclass(frozen=True)
class Layout:
    name: str
    description: str
    nodes: dict[str, tuple[float, float]]
    junction_types: dict[str, str]  # node -> netconvert type (traffic_light, allway_stop, priority)
    streets: tuple[Street, ...]
    multi_lane: bool = False
    extra_netconvert: tuple[str, ...] = field(default=())


def _grid_nodes(xs, ys):
    return {f"j{c}{r}": (float(x), float(y)) for c, x in enumerate(xs) for r, y in enumerate(ys)}


def _grid_streets(xs, ys, removed=(), **kw):
    streets = []
    for c in range(len(xs)):
        for r in range(len(ys)):
            if c + 1 < len(xs) and (f"j{c}{r}", f"j{c + 1}{r}") not in removed:
                streets.append(Street(f"j{c}{r}", f"j{c + 1}{r}", **kw))
            if r + 1 < len(ys) and (f"j{c}{r}", f"j{c}{r + 1}") not in removed:
                streets.append(Street(f"j{c}{r}", f"j{c}{r + 1}", **kw))
    return streets


def _town01() -> Layout:
    xs, ys = [0, 100, 200, 300, 400], [0, 110, 220, 330]
    nodes = _grid_nodes(xs, ys)
    streets = _grid_streets(xs, ys, removed={("j21", "j22")})
    types = {n: "traffic_light" for n in nodes}
    for corner in ("j00", "j40", "j03", "j43"):
        types[corner] = "priority"
    types["j01"] = types["j42"] = "allway_stop"
    types["j20"] = types["j23"] = "priority"
    return Layout(
        "town01",
        "Training town: one lane each way, T-junctions and crossroads, 400 m x 330 m",
        nodes,
        types,
        tuple(streets),
    )


def _town02() -> Layout:
    xs, ys = [0, 70, 135, 200], [0, 95, 200]
    nodes = _grid_nodes(xs, ys)
    streets = _grid_streets(xs, ys)
    types = {n: "traffic_light" for n in nodes}
    for corner in ("j00", "j30", "j02", "j32"):
        types[corner] = "priority"
    types["j01"] = "allway_stop"
    types["j22"] = "priority"
    return Layout(
        "town02",
        "Unseen test town: one lane each way, a smaller layout, 200 m x 200 m",
        nodes,
        types,
        tuple(streets),
    )


def _town05() -> Layout:
    xs, ys = [0, 160, 320, 480], [0, 160, 320]
    nodes = _grid_nodes(xs, ys)
    types = {n: "traffic_light" for n in nodes}
    streets = []
    for s in _grid_streets(xs, ys, lanes=2, speed_mps=13.89, priority=3, kind="arterial"):
        # the middle east-west arterial has three lanes per direction
        three = s.a[2] == s.b[2] == "1" and s.a[1] != s.b[1]
        streets.append(Street(s.a, s.b, lanes=3 if three else 2, speed_mps=13.89, priority=3, kind="arterial"))
    # A clockwise one-way ring road (two lanes) around the grid, joined by one-way ramps on its right.
    x0, x1, y0, y1 = -130.0, 610.0, -130.0, 450.0
    ring: list[tuple[str, tuple[float, float]]] = []  # clockwise order, starting bottom-left
    ramps: list[Street] = []

    def ramp_pair(side, grid_node, off_xy, on_xy):
        off, on = f"r{side}{grid_node}off", f"r{side}{grid_node}on"
        ring_pts[off], ring_pts[on] = off_xy, on_xy
        ramps.append(Street(off, grid_node, lanes=1, speed_mps=11.11, priority=1, one_way=True, kind="ramp"))
        ramps.append(Street(grid_node, on, lanes=1, speed_mps=11.11, priority=1, one_way=True, kind="ramp"))

    ring_pts: dict[str, tuple[float, float]] = {}
    for r, y in enumerate(ys):  # west side, northbound: off-ramp before, on-ramp after
        ramp_pair("w", f"j0{r}", (x0, y - 50.0), (x0, y + 50.0))
    for c, x in enumerate(xs[1:3], start=1):  # north side, eastbound
        ramp_pair("n", f"j{c}2", (x - 50.0, y1), (x + 50.0, y1))
    for r, y in enumerate(ys):  # east side, southbound
        ramp_pair("e", f"j3{r}", (x1, y + 50.0), (x1, y - 50.0))
    for c, x in enumerate(xs[1:3], start=1):  # south side, westbound
        ramp_pair("s", f"j{c}0", (x + 50.0, y0), (x - 50.0, y0))
    corners = {"rc_sw": (x0, y0), "rc_nw": (x0, y1), "rc_ne": (x1, y1), "rc_se": (x1, y0)}

    def side_key(item):
        name, (x, y) = item
        # position along the clockwise loop, starting at the south-west corner going north
        if x == x0:
            return (0, y)
        if y == y1:
            return (1, x)
        if x == x1:
            return (2, -y)
        return (3, -x)

    pts = {**ring_pts, **corners}
    order = sorted(pts.items(), key=side_key)
    # a corner belongs at the start of its side: fix the order of the corners explicitly
    order = [o for o in order if not o[0].startswith("rc_")]
    seq = ["rc_sw"] + [n for n, p in order if p[0] == x0] + ["rc_nw"]
    seq += [n for n, p in order if p[1] == y1 and p[0] != x0] + ["rc_ne"]
    seq += [n for n, p in order if p[0] == x1 and p[1] != y1] + ["rc_se"]
    seq += [n for n, p in order if p[1] == y0 and p[0] not in (x0, x1)]
    ring = [(n, pts[n]) for n in seq]
    for i, (name, _xy) in enumerate(ring):
        nxt = ring[(i + 1) % len(ring)][0]
        streets.append(Street(name, nxt, lanes=2, speed_mps=16.67, priority=5, one_way=True, kind="ring"))
    for name, xy in ring:
        nodes[name] = xy
        types[name] = "priority"
    streets.extend(ramps)
    return Layout(
        "town05",
        "Multi-lane town: 2-3 lane arterials in a grid, a two-lane ring road with on/off ramps",
        nodes,
        types,
        tuple(streets),
        multi_lane=True,
    )


LAYOUTS = {"town01": _town01, "town02": _town02, "town05": _town05}
assert tuple(LAYOUTS) == TOWN_NAMES, "harness.core.config.TOWN_NAMES must name the layouts"


def layout(name: str) -> Layout:
    if name not in LAYOUTS:
        raise SumodriveError(f"unknown town {name!r}; valid towns: {', '.join(TOWN_NAMES)}")
    return LAYOUTS[name]()


def town_dir(name: str) -> Path:
    return TOWNS_DIR / name


def net_file(name: str) -> Path:
    return town_dir(name) / f"{name}.net.xml"


def scenery_file(name: str) -> Path:
    return town_dir(name) / "scenery.json"


# ------------------------------------------------------------------------------------------ sources


def write_sources(lay: Layout, folder: Path) -> list[Path]:
    """Write ``<town>.nod.xml`` and ``<town>.edg.xml`` for a layout; returns the paths."""
    folder.mkdir(parents=True, exist_ok=True)
    nod = folder / f"{lay.name}.nod.xml"
    edg = folder / f"{lay.name}.edg.xml"
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<nodes>"]
    for n in sorted(lay.nodes):
        x, y = lay.nodes[n]
        lines.append(f'    <node id="{n}" x="{x:.2f}" y="{y:.2f}" type="{lay.junction_types[n]}"/>')
    lines.append("</nodes>")
    atomic_write_text(nod, "\n".join(lines) + "\n")
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<edges>"]
    for s in lay.streets:
        directions = [(s.a, s.b, s.shape)] if s.one_way else [(s.a, s.b, s.shape), (s.b, s.a, s.shape[::-1])]
        for a, b, shape in directions:
            attrs = (
                f'id="{a}_{b}" from="{a}" to="{b}" numLanes="{s.lanes}" speed="{s.speed_mps:.2f}" '
                f'priority="{s.priority}" width="{LANE_WIDTH_M}" type={quoteattr(s.kind)}'
            )
            if shape:
                pts = [lay.nodes[a], *shape, lay.nodes[b]]
                attrs += ' shape="' + " ".join(f"{x:.2f},{y:.2f}" for x, y in pts) + '"'
            lines.append(f"    <edge {attrs}/>")
    lines.append("</edges>")
    atomic_write_text(edg, "\n".join(lines) + "\n")
    return [nod, edg]


def _netconvert_binary() -> str:
    try:
        import sumo  # eclipse-sumo

        exe = Path(sumo.SUMO_HOME) / "bin" / "netconvert"
        if exe.exists():
            return str(exe)
    except ImportError:
        pass
    exe = shutil.which("netconvert")
    if exe is None:
        raise SumodriveError("netconvert not found; install the build extra: pip install 'sumodrive[build]'")
    return exe


NETCONVERT_OPTIONS = (
    "--offset.disable-normalization", "true",
    "--no-turnarounds", "true",
    "--sidewalks.guess", "true",
    "--sidewalks.guess.max-speed", "14",
    "--default.sidewalk-width", str(SIDEWALK_WIDTH_M),
    "--crossings.guess", "true",
    "--walkingareas", "true",
    "--junctions.corner-detail", "6",
    "--junctions.limit-turn-speed", "5.5",
    "--tls.default-type", "static",
    "--tls.cycle.time", "60",
    "--tls.yellow.time", "3",
    "--default.junctions.radius", "6",
    "--no-warnings", "true",
)  # fmt: skip


def build_town(name: str, out_dir: Path | None = None) -> Path:
    """Regenerate a town's sources, network and scenery; returns the network path."""
    lay = layout(name)
    folder = out_dir or town_dir(name)
    nod, edg = write_sources(lay, folder)
    net = folder / f"{name}.net.xml"
    with tempfile.TemporaryDirectory() as tmp:
        tmp_net = Path(tmp) / net.name
        cmd = [
            _netconvert_binary(), "--node-files", str(nod), "--edge-files", str(edg),
            "--output-file", str(tmp_net), *NETCONVERT_OPTIONS,
        ]  # fmt: skip
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise SumodriveError(f"netconvert failed for {name}: {proc.stderr.strip().splitlines()[-1:]}")
        os.replace(tmp_net, net)
    scenery = generate_scenery(lay, net)
    atomic_write_text(folder / "scenery.json", json.dumps(scenery, indent=1, sort_keys=True) + "\n")
    return net


def strip_header(text: str) -> str:
    """The network file without netconvert's header comment (which records time and paths)."""
    return re.sub(r"<!--.*?-->", "", text, count=1, flags=re.S)


# ------------------------------------------------------------------------------------------ scenery


def _rng_for(name: str) -> np.random.Generator:
    seed = int.from_bytes(hashlib.sha256(f"sumodrive-scenery-{name}".encode()).digest()[:8], "little")
    return np.random.default_rng(seed)


def _r(v: float) -> float:
    return round(float(v), 2)


def generate_scenery(lay: Layout, net_path: Path) -> dict:
    """Buildings, trees, street poles, stop signs and traffic-light poles, from the built network.

    Deterministic: the random draws come from a generator seeded by the town's name. Returned as a
    JSON-ready dict (coordinates in metres, the network's frame)."""
    import shapely
    import sumolib
    from shapely.geometry import LineString, Point, Polygon, box
    from shapely.ops import unary_union

    net = sumolib.net.readNet(str(net_path), withInternal=True, withPedestrianConnections=True)
    rng = _rng_for(lay.name)
    paved = []
    sidewalk_lines = []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = lane.getShape()
            if len(shape) < 2:
                continue
            paved.append(LineString(shape).buffer(lane.getWidth() / 2.0 + 0.3, cap_style="flat"))
            if not edge.isSpecial() and lane.allows("pedestrian") and not lane.allows("passenger"):
                sidewalk_lines.append((LineString(shape), lane.getWidth(), edge.getID()))
    for node in net.getNodes():
        shape = node.getShape()
        if len(shape) >= 3:
            paved.append(Polygon(shape).buffer(0.3))
    paved_union = unary_union(paved)
    xmin, ymin, xmax, ymax = paved_union.bounds
    margin = 45.0
    area = box(xmin - margin, ymin - margin, xmax + margin, ymax + margin)
    blocks = area.difference(paved_union.buffer(1.5))
    block_polys = [g for g in getattr(blocks, "geoms", [blocks]) if g.area > 150.0]
    block_polys.sort(key=lambda p: (round(p.centroid.x, 1), round(p.centroid.y, 1)))

    buildings = []
    for poly in block_polys:
        inset = poly.buffer(-1.5)
        if inset.is_empty:
            continue
        parts = [g for g in getattr(inset, "geoms", [inset]) if g.area > 60.0]
        for part in parts:
            ring = LineString(part.exterior.coords)
            length = ring.length
            s = float(rng.uniform(0.0, 6.0))
            placed = []
            while s < length - 8.0:
                width = float(rng.uniform(12.0, 24.0))
                depth = float(rng.uniform(9.0, 16.0))
                p0 = ring.interpolate(s)
                p1 = ring.interpolate(min(s + width, length))
                dx, dy = p1.x - p0.x, p1.y - p0.y
                norm = math.hypot(dx, dy)
                if norm < 6.0:
                    s += width
                    continue
                ux, uy = dx / norm, dy / norm
                # the block's interior is to the left of its exterior ring when it runs CCW
                nx, ny = (-uy, ux) if part.exterior.is_ccw else (uy, -ux)
                quad = Polygon(
                    [
                        (p0.x, p0.y),
                        (p1.x, p1.y),
                        (p1.x + nx * depth, p1.y + ny * depth),
                        (p0.x + nx * depth, p0.y + ny * depth),
                    ]
                )
                lot = quad.intersection(part)
                for other in placed:
                    lot = lot.difference(other.buffer(0.5))
                lot = _largest_polygon(lot)
                if lot is not None and lot.area > 50.0:
                    lot = lot.simplify(0.3)
                    if lot.geom_type == "Polygon" and lot.is_valid and lot.area > 50.0:
                        placed.append(lot)
                        height = float(
                            rng.choice([7.0, 10.0, 13.0, 16.0, 22.0, 30.0], p=[0.2, 0.25, 0.2, 0.15, 0.12, 0.08])
                        )
                        height *= float(rng.uniform(0.85, 1.15))
                        coords = list(lot.exterior.coords)[:-1]
                        if not lot.exterior.is_ccw:
                            coords = coords[::-1]
                        buildings.append(
                            {
                                "footprint": [[_r(x), _r(y)] for x, y in coords],
                                "height_m": _r(height),
                                "facade": int(rng.integers(0, 6)),
                            }
                        )
                s += width + float(rng.uniform(0.5, 4.0))

    building_union = unary_union([Polygon(b["footprint"]) for b in buildings]) if buildings else Polygon()
    obstacles = unary_union([paved_union, building_union.buffer(1.0)])

    trees, poles = [], []
    sidewalk_lines.sort(key=lambda t: t[2])
    for line, width, _edge_id in sidewalk_lines:
        if line.length < 8.0:
            continue
        # the sidewalk lane is lane 0, on the right of the road: its outer edge is to the right
        for kind, spacing, offset in (("pole", 30.0, width / 2.0 - 0.35), ("tree", 14.0, width / 2.0 + 1.2)):
            s = float(rng.uniform(2.0, spacing / 2.0))
            while s < line.length - 2.0:
                p = line.interpolate(s)
                q = line.interpolate(min(s + 0.5, line.length))
                dx, dy = q.x - p.x, q.y - p.y
                n = math.hypot(dx, dy) or 1.0
                rx, ry = dy / n, -dx / n  # right-hand normal
                x, y = p.x + rx * offset, p.y + ry * offset
                pt = Point(x, y)
                if kind == "pole":
                    if not building_union.contains(pt):
                        poles.append({"x": _r(x), "y": _r(y), "height_m": 7.0, "radius_m": 0.15})
                else:
                    if not obstacles.buffer(0.2).contains(pt):
                        trees.append(
                            {
                                "x": _r(x),
                                "y": _r(y),
                                "height_m": _r(rng.uniform(5.0, 9.0)),
                                "crown_radius_m": _r(rng.uniform(1.6, 2.8)),
                                "trunk_radius_m": 0.2,
                            }
                        )
                s += spacing * float(rng.uniform(0.8, 1.2))

    signs, light_poles = [], []
    for node in sorted(net.getNodes(), key=lambda n: n.getID()):
        ntype = node.getType()
        for edge in sorted(node.getIncoming(), key=lambda e: e.getID()):
            if edge.isSpecial():
                continue
            lanes = [ln for ln in edge.getLanes() if ln.allows("passenger")]
            if not lanes:
                continue
            outer = lanes[0]  # rightmost drivable lane
            shape = outer.getShape()
            (ax, ay), (bx, by) = shape[-2], shape[-1]
            n = math.hypot(bx - ax, by - ay) or 1.0
            ux, uy = (bx - ax) / n, (by - ay) / n
            rx, ry = uy, -ux
            off = outer.getWidth() / 2.0 + (SIDEWALK_WIDTH_M * 0.6 if edge.getLane(0) is not outer else 0.8)
            x, y = bx + rx * off - ux * 1.0, by + ry * off - uy * 1.0
            heading = math.atan2(uy, ux)
            if ntype in ("allway_stop", "priority_stop"):
                signs.append(
                    {
                        "x": _r(x),
                        "y": _r(y),
                        "heading_rad": round(heading, 4),
                        "kind": "stop",
                        "edge": edge.getID(),
                    }
                )
            elif ntype == "traffic_light":
                light_poles.append(
                    {
                        "x": _r(x),
                        "y": _r(y),
                        "heading_rad": round(heading, 4),
                        "tls": node.getID(),
                        "edge": edge.getID(),
                        "lanes": [ln.getID() for ln in lanes],
                        "arm_m": _r(sum(ln.getWidth() for ln in lanes) - outer.getWidth() / 2.0 + 0.5),
                    }
                )
    # keep poles and trees away from signs and light poles
    del shapely
    return {
        "town": lay.name,
        "bounds": [_r(xmin - margin), _r(ymin - margin), _r(xmax + margin), _r(ymax + margin)],
        "buildings": buildings,
        "trees": trees,
        "poles": poles,
        "signs": signs,
        "traffic_lights": light_poles,
    }


def _largest_polygon(geom):
    if geom.is_empty:
        return None
    if geom.geom_type == "Polygon":
        return geom
    polys = [g for g in getattr(geom, "geoms", []) if g.geom_type == "Polygon"]
    return max(polys, key=lambda g: g.area) if polys else None

"""Dynamic actors of one frame as triangles: vehicles, pedestrians, and traffic-lamp colours.

Every actor kind has a template mesh in normalised coordinates (x in [-0.5, 0.5] along the heading,
y in [-0.5, 0.5] to the left, z in [0, 1] up) that is scaled by the actor's true size, turned by
its heading and moved to its position with numpy, all actors of a kind at once.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass
from functools import cache

import numpy as np

from harness.types import Snapshot
from render import labels as L
from render.scene import (
    LAMP_GREEN,
    LAMP_RED,
    LAMP_YELLOW,
    MAT_CAR_PAINT,
    MAT_CLOTH,
    MAT_GLASS,
    MAT_METAL,
    MAT_SKIN,
    MAT_TIRE,
    StaticScene,
    box_mesh,
    face_normals,
)  # fmt: skip

GLASS_RGB = (38, 46, 56)
TIRE_RGB = (25, 25, 27)
CARGO_RGB = (205, 205, 200)

#: Lamp colours when lit, and when dark (rows: red, yellow, green).
LAMP_ON_RGB = np.array([(255, 45, 35), (255, 190, 30), (40, 255, 120)], dtype=np.uint8)
LAMP_OFF_RGB = np.array([(55, 18, 16), (55, 45, 14), (14, 50, 28)], dtype=np.uint8)

SHIRT_RGB = np.array(
    [(200, 40, 40), (40, 70, 160), (230, 230, 225), (40, 40, 45), (60, 130, 70), (220, 170, 40),
     (120, 60, 140), (160, 160, 165), (230, 120, 60), (70, 150, 190)], dtype=np.uint8)  # fmt: skip
TROUSER_RGB = np.array([(35, 40, 70), (30, 30, 32), (90, 80, 65), (60, 62, 70), (140, 120, 90)], np.uint8)
SKIN_RGB = np.array([(235, 195, 165), (200, 150, 110), (150, 100, 70), (95, 65, 45)], dtype=np.uint8)


@dataclass(frozen=True)
class Template:
    """A unit actor mesh: vertices (T, 3) normalised, faces (M, 3), per face: paint (M,) bool (takes
    the actor's colour), color (M, 3) uint8 otherwise, material (M,) uint8."""

    vertices: np.ndarray
    faces: np.ndarray
    paint: np.ndarray
    color: np.ndarray
    material: np.ndarray


def _assemble(parts) -> Template:
    """parts: iterable of (vertices, faces, paint, color, material)."""
    vs, fs, ps, cs, ms, n = [], [], [], [], [], 0
    for v, f, paint, color, mat in parts:
        vs.append(v)
        fs.append(f + n)
        n += len(v)
        m = len(f)
        ps.append(np.full(m, paint))
        cs.append(np.broadcast_to(np.asarray(color, np.uint8), (m, 3)))
        ms.append(np.full(m, mat, np.uint8))
    return Template(np.concatenate(vs), np.concatenate(fs), np.concatenate(ps), np.concatenate(cs),
                    np.concatenate(ms))  # fmt: skip


def _box(x0, x1, y0, y1, z0, z1):
    v, f = box_mesh(((x0 + x1) / 2, (y0 + y1) / 2, z0), (x1 - x0, y1 - y0, z1 - z0))
    return v, f


def _cabin(x0b, x1b, x0t, x1t, hw_b, hw_t, z0, z1):
    """A tapered cabin: bottom rectangle x [x0b, x1b] half-width hw_b at z0, top at z1.

    Returns (vertices, side faces (glass), roof faces)."""
    v = np.array([[x0b, -hw_b, z0], [x1b, -hw_b, z0], [x1b, hw_b, z0], [x0b, hw_b, z0],
                  [x0t, -hw_t, z1], [x1t, -hw_t, z1], [x1t, hw_t, z1], [x0t, hw_t, z1]])  # fmt: skip
    sides = np.array([(0, 1, 5), (0, 5, 4), (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)])
    roof = np.array([(4, 5, 6), (4, 6, 7)])
    return v, sides, roof


def _wheels(xs, z1, hw=0.5, thick=0.12, length=0.15):
    parts = []
    for x in xs:
        for side in (-1, 1):
            y0 = side * hw - (thick if side > 0 else 0.0)
            parts.append((*_box(x - length / 2, x + length / 2, y0, y0 + thick, 0.0, z1), False, TIRE_RGB,
                          MAT_TIRE))  # fmt: skip
    return parts


@cache
def template(kind: str) -> Template:
    """The unit mesh of a vehicle type (car, van, truck, bus, motorcycle, bicycle) or "pedestrian"."""
    if kind in ("car", "van"):
        if kind == "car":
            body = _box(-0.5, 0.5, -0.5, 0.5, 0.17, 0.55)
            cv, cs, cr = _cabin(-0.33, 0.22, -0.25, 0.05, 0.48, 0.4, 0.55, 1.0)
        else:
            body = _box(-0.5, 0.5, -0.5, 0.5, 0.14, 0.5)
            cv, cs, cr = _cabin(-0.5, 0.32, -0.5, 0.22, 0.5, 0.46, 0.5, 1.0)
        parts = [(*body, True, (0, 0, 0), MAT_CAR_PAINT), (cv, cs, False, GLASS_RGB, MAT_GLASS),
                 (cv, cr, True, (0, 0, 0), MAT_CAR_PAINT)]  # fmt: skip
        parts += _wheels((-0.32, 0.32), 0.3)
        return _assemble(parts)
    if kind == "truck":
        parts = [
            (*_box(0.3, 0.5, -0.5, 0.5, 0.12, 0.62), True, (0, 0, 0), MAT_CAR_PAINT),
            (*_box(0.3, 0.5, -0.48, 0.48, 0.62, 0.8), False, GLASS_RGB, MAT_GLASS),
            (*_box(0.3, 0.5, -0.5, 0.5, 0.8, 0.85), True, (0, 0, 0), MAT_CAR_PAINT),
            (*_box(-0.5, 0.28, -0.5, 0.5, 0.15, 1.0), False, CARGO_RGB, MAT_METAL),
        ]
        parts += _wheels((-0.35, -0.2, 0.4), 0.17)
        return _assemble(parts)
    if kind == "bus":
        parts = [
            (*_box(-0.5, 0.5, -0.5, 0.5, 0.1, 0.5), True, (0, 0, 0), MAT_CAR_PAINT),
            (*_box(-0.5, 0.5, -0.49, 0.49, 0.5, 0.85), False, GLASS_RGB, MAT_GLASS),
            (*_box(-0.5, 0.5, -0.5, 0.5, 0.85, 1.0), True, (0, 0, 0), MAT_CAR_PAINT),
        ]
        parts += _wheels((-0.3, 0.35), 0.15)
        return _assemble(parts)
    if kind in ("motorcycle", "bicycle"):
        parts = [
            (*_box(-0.5, 0.5, -0.12, 0.12, 0.0, 0.4), True, (0, 0, 0), MAT_CAR_PAINT),
            (*_box(-0.2, 0.08, -0.3, 0.3, 0.4, 0.55), False, TROUSER_RGB[0], MAT_CLOTH),
            (*_box(-0.2, 0.05, -0.3, 0.3, 0.55, 0.85), False, SHIRT_RGB[1], MAT_CLOTH),
            (*_box(-0.15, 0.05, -0.14, 0.14, 0.86, 1.0), False, (30, 30, 30), MAT_METAL),
        ]
        return _assemble(parts)
    if kind == "pedestrian":
        parts = [  # legs, torso, head; paint marks the shirt (the per-actor colour)
            (*_box(-0.2, 0.2, -0.3, -0.02, 0.0, 0.5), False, TROUSER_RGB[0], MAT_CLOTH),
            (*_box(-0.2, 0.2, 0.02, 0.3, 0.0, 0.5), False, TROUSER_RGB[0], MAT_CLOTH),
            (*_box(-0.28, 0.28, -0.45, 0.45, 0.5, 0.82), True, (0, 0, 0), MAT_CLOTH),
            (*_box(-0.22, 0.22, -0.16, 0.16, 0.84, 1.0), False, SKIN_RGB[0], MAT_SKIN),
        ]
        return _assemble(parts)
    raise ValueError(f"no actor template for {kind!r}")


@dataclass(frozen=True)
class ActorMesh:
    """Triangles of the frame's actors in the world frame.

    vertices (V, 3) float64; faces (F, 3) int64; per face: label (F,) uint8, color (F, 3) uint8,
    material (F,) uint8, normal (F, 3) float32, actor (F,) int32 index into ``aabb``;
    aabb (A, 2, 3) the min / max corner of each actor; actor ``a`` owns the faces
    ``face_start[a]:[a + 1]`` ((A + 1,) int64); faces32 (F, 3) the faces as int32."""

    vertices: np.ndarray
    faces: np.ndarray
    label: np.ndarray
    color: np.ndarray
    material: np.ndarray
    normal: np.ndarray
    actor: np.ndarray
    aabb: np.ndarray
    face_start: np.ndarray
    faces32: np.ndarray

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])


@cache
def _template_normals_of(kind: str) -> np.ndarray:
    t = template(kind)
    return face_normals(t.vertices, t.faces).astype(np.float64)


def _template_normals(t: Template) -> np.ndarray:
    for kind in ("car", "van", "truck", "bus", "motorcycle", "bicycle", "pedestrian"):
        if template(kind) is t:
            return _template_normals_of(kind)
    return face_normals(t.vertices, t.faces).astype(np.float64)


def _place_normals(t: Template, heading: np.ndarray, size: np.ndarray) -> np.ndarray:
    """Face normals (N, M, 3) float32 of the placed copies: scaled by 1 / size, then turned."""
    n = _template_normals(t)[None, :, :] / size[:, None, :]  # (N, M, 3)
    n /= np.linalg.norm(n, axis=2, keepdims=True)
    c, s = np.cos(heading)[:, None], np.sin(heading)[:, None]
    out = np.empty_like(n, dtype=np.float32)
    out[..., 0] = c * n[..., 0] - s * n[..., 1]
    out[..., 1] = s * n[..., 0] + c * n[..., 1]
    out[..., 2] = n[..., 2]
    return out


def _place_aabb(xyz: np.ndarray, heading: np.ndarray, size: np.ndarray) -> np.ndarray:
    """(N, 2, 3) boxes holding the unit box [-0.5, 0.5]^2 x [0, 1] placed like the actors."""
    c, s = np.abs(np.cos(heading)), np.abs(np.sin(heading))
    hx = 0.5 * (c * size[:, 0] + s * size[:, 1])
    hy = 0.5 * (s * size[:, 0] + c * size[:, 1])
    lo = np.column_stack([xyz[:, 0] - hx, xyz[:, 1] - hy, xyz[:, 2]])
    hi = np.column_stack([xyz[:, 0] + hx, xyz[:, 1] + hy, xyz[:, 2] + size[:, 2]])
    return np.stack([lo, hi], axis=1)


def _place(t: Template, xyz: np.ndarray, heading: np.ndarray, size: np.ndarray):
    """Template copies for N actors: vertices (N, T, 3)."""
    v = t.vertices[None, :, :] * size[:, None, :]  # (N, T, 3)
    c, s = np.cos(heading)[:, None], np.sin(heading)[:, None]
    out = np.empty_like(v)
    out[..., 0] = c * v[..., 0] - s * v[..., 1] + xyz[:, None, 0]
    out[..., 1] = s * v[..., 0] + c * v[..., 1] + xyz[:, None, 1]
    out[..., 2] = v[..., 2] + xyz[:, None, 2]
    return out


def _id_hash(ids: np.ndarray) -> np.ndarray:
    """(N,) uint32 stable hash of each id string (crc32, not Python's salted hash)."""
    return np.array([zlib.crc32(str(i).encode()) for i in ids], dtype=np.uint32).reshape(-1)


def build_actors(snapshot: Snapshot, exclude_vehicle: str | None = None) -> ActorMesh:
    """The vehicles and pedestrians of ``snapshot`` as one mesh (labels Vehicle 10, Pedestrian 4);
    the vehicle ``exclude_vehicle`` (e.g. the ego, when a snapshot holds it) is left out."""
    groups = []  # (template, xyz, heading, size, paint colour (N, 3), label, extra colours or None)
    vtypes = np.asarray(snapshot.vehicle_types).astype(str).reshape(-1)
    keep = np.ones(len(vtypes), dtype=bool)
    if exclude_vehicle is not None:
        keep = np.asarray(snapshot.vehicle_ids).astype(str).reshape(-1) != exclude_vehicle
    for kind in ("car", "van", "truck", "bus", "motorcycle", "bicycle"):
        sel = np.flatnonzero((vtypes == kind) & keep)
        if len(sel):
            groups.append((template(kind), snapshot.vehicle_xyz[sel], snapshot.vehicle_heading[sel],
                           snapshot.vehicle_size[sel], np.asarray(snapshot.vehicle_color[sel], np.uint8),
                           L.VEHICLE, None))  # fmt: skip
    other = np.flatnonzero(~np.isin(vtypes, ["car", "van", "truck", "bus", "motorcycle", "bicycle"]) & keep)
    if len(other):
        groups.append((template("car"), snapshot.vehicle_xyz[other], snapshot.vehicle_heading[other],
                       snapshot.vehicle_size[other], np.asarray(snapshot.vehicle_color[other], np.uint8),
                       L.VEHICLE, None))  # fmt: skip
    n_ped = len(snapshot.pedestrian_ids)
    if n_ped:
        h = _id_hash(snapshot.pedestrian_ids)
        shirt = SHIRT_RGB[h % len(SHIRT_RGB)]
        trousers = TROUSER_RGB[(h // 16) % len(TROUSER_RGB)]
        skin = SKIN_RGB[(h // 256) % len(SKIN_RGB)]
        groups.append((template("pedestrian"), snapshot.pedestrian_xyz, snapshot.pedestrian_heading,
                       snapshot.pedestrian_size, shirt, L.PEDESTRIAN, (trousers, skin)))  # fmt: skip
    verts, faces, label, color, mat, actor, aabb, normals = [], [], [], [], [], [], [], []
    nv = na = 0
    for t, xyz, heading, size, paint, label_id, extra in groups:
        xyz = np.asarray(xyz, np.float64).reshape(-1, 3)
        size = np.asarray(size, np.float64).reshape(-1, 3)
        n = len(xyz)
        heading = np.asarray(heading, np.float64).reshape(-1)
        v = _place(t, xyz, heading, size)  # (N, T, 3)
        normals.append(_place_normals(t, heading, size).reshape(-1, 3))
        nt, mt = t.vertices.shape[0], t.faces.shape[0]
        verts.append(v.reshape(-1, 3))
        faces.append((t.faces[None] + (nv + nt * np.arange(n))[:, None, None]).reshape(-1, 3))
        nv += n * nt
        col = np.where(t.paint[None, :, None], paint[:, None, :], t.color[None])  # (N, M, 3)
        if extra is not None:  # pedestrians: trousers and skin per person
            trousers, skin = extra
            is_skin = (t.material == MAT_SKIN)[None, :, None]
            is_legs = (~t.paint & (t.material == MAT_CLOTH))[None, :, None]
            col = np.where(is_skin, skin[:, None, :], np.where(is_legs, trousers[:, None, :], col))
        color.append(col.reshape(-1, 3))
        label.append(np.full(n * mt, label_id, np.uint8))
        mat.append(np.tile(t.material, n))
        actor.append(np.repeat(na + np.arange(n, dtype=np.int32), mt))
        aabb.append(_place_aabb(xyz, heading, size))
        na += n
    if not verts:
        return ActorMesh(np.zeros((0, 3)), np.zeros((0, 3), np.int64), np.zeros(0, np.uint8),
                         np.zeros((0, 3), np.uint8), np.zeros(0, np.uint8), np.zeros((0, 3), np.float32),
                         np.zeros(0, np.int32), np.zeros((0, 2, 3)), np.zeros(1, np.int64),
                         np.zeros((0, 3), np.int32))  # fmt: skip
    vv, ff = np.concatenate(verts), np.concatenate(faces)
    actor_of_face = np.concatenate(actor)
    face_start = np.zeros(na + 1, np.int64)
    np.cumsum(np.bincount(actor_of_face, minlength=na), out=face_start[1:])
    return ActorMesh(vv, ff, np.concatenate(label), np.ascontiguousarray(np.concatenate(color)),
                     np.concatenate(mat), np.concatenate(normals), actor_of_face,
                     np.concatenate(aabb), face_start, ff.astype(np.int32))  # fmt: skip


def lamp_states(scene: StaticScene, snapshot: Snapshot) -> np.ndarray:
    """(N,) bool: whether each lamp of ``scene`` is lit in ``snapshot``.

    A head shows the most permissive state among the links of its lane (green over yellow over
    red); states other than r / y / g / G / u (e.g. 'o', off) light nothing."""
    state_of: dict[tuple[str, str], int] = {}
    rank = {"r": LAMP_RED, "u": LAMP_YELLOW, "y": LAMP_YELLOW, "Y": LAMP_YELLOW, "g": LAMP_GREEN,
            "G": LAMP_GREEN, "s": LAMP_RED}  # fmt: skip
    order = {LAMP_RED: 0, LAMP_YELLOW: 1, LAMP_GREEN: 2}
    for tls, lane, st in zip(snapshot.light_tls, snapshot.light_in_lane, snapshot.light_state, strict=True):
        slot = rank.get(str(st))
        if slot is None:
            continue
        key = (str(tls), str(lane))
        if key not in state_of or order[slot] > order[state_of[key]]:
            state_of[key] = slot
    lit = np.zeros(len(scene.lamp_tls), dtype=bool)
    for i, (tls, lane, slot) in enumerate(zip(scene.lamp_tls, scene.lamp_lane, scene.lamp_slot, strict=True)):
        lit[i] = state_of.get((str(tls), str(lane)), -1) == int(slot)
    return lit


def lamp_colors(scene: StaticScene, snapshot: Snapshot) -> np.ndarray:
    """(N, 3) uint8 colour of each lamp of ``scene`` for ``snapshot`` (lit or dark)."""
    lit = lamp_states(scene, snapshot)
    slot = scene.lamp_slot.astype(np.int64)
    return np.where(lit[:, None], LAMP_ON_RGB[slot], LAMP_OFF_RGB[slot]).astype(np.uint8)

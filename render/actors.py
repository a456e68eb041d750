"""Dynamic actors of one frame as triangles: vehicles, pedestrians, and traffic-lamp colours.

Every actor kind has a template mesh in normalised coordinates (x in [-0.5, 0.5] along the heading,
y in [-0.5, 0.5] to the left, z in [0, 1] up), assembled from trimesh boxes
(``trimesh.creation.box``; a car's cabin is a box with its top face narrowed) with
``trimesh.util.concatenate``, that is scaled by the actor's true size, turned by its heading and
moved to its position by one numba kernel (``build_actors``; ``build_actors_reference`` is its numpy
twin), all actors of a frame at once.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass
from functools import cache, lru_cache

import numpy as np
import trimesh
from numba import njit

from sumodrive.harness.core.types import Snapshot
from sumodrive.render import labels as L
from sumodrive.render.scene import (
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
    """parts: iterable of (trimesh.Trimesh, paint, color, material), concatenated in order."""
    parts = list(parts)
    mesh = trimesh.util.concatenate([p[0] for p in parts])
    counts = [len(p[0].faces) for p in parts]
    paint = np.repeat([bool(p[1]) for p in parts], counts)
    color = np.repeat(np.array([np.asarray(p[2], np.uint8) for p in parts], np.uint8).reshape(-1, 3), counts, axis=0)
    mat = np.repeat(np.array([p[3] for p in parts], np.uint8), counts)
    return Template(np.asarray(mesh.vertices, np.float64), np.asarray(mesh.faces, np.int64), paint, color, mat)


def _box(x0, x1, y0, y1, z0, z1) -> trimesh.Trimesh:
    """The closed box [x0, x1] x [y0, y1] x [z0, z1] (``trimesh.creation.box``, wound outwards)."""
    return trimesh.creation.box(bounds=((x0, y0, z0), (x1, y1, z1)))


def _cabin(x0b, x1b, x0t, x1t, hw_b, hw_t, z0, z1) -> tuple[trimesh.Trimesh, trimesh.Trimesh]:
    """A tapered cabin: bottom rectangle x [x0b, x1b] half-width hw_b at z0, top x [x0t, x1t] half-width
    hw_t at z1, open at the bottom (it sits on the body): a trimesh box over the bottom rectangle
    with its top face narrowed (every face stays planar and wound outwards).

    Returns (the sides (glass), the roof)."""
    box = _box(x0b, x1b, -hw_b, hw_b, z0, z1)
    v = box.vertices.copy()
    top = v[:, 2] > 0.5 * (z0 + z1)
    front = v[:, 0] > 0.5 * (x0b + x1b)
    lft = v[:, 1] > 0.0
    v[:, 0] = np.where(top, np.where(front, x1t, x0t), np.where(front, x1b, x0b))
    v[:, 1] = np.where(lft, 1.0, -1.0) * np.where(top, hw_t, hw_b)
    v[:, 2] = np.where(top, z1, z0)
    cabin = trimesh.Trimesh(v, box.faces, process=False)
    nz = cabin.face_normals[:, 2]
    sides, roof = cabin.submesh([np.flatnonzero(np.abs(nz) < 0.99), np.flatnonzero(nz >= 0.99)])
    return sides, roof


def _wheels(xs, z1, hw=0.5, thick=0.12, length=0.15):
    parts = []
    for x in xs:
        for side in (-1, 1):
            y0 = side * hw - (thick if side > 0 else 0.0)
            parts.append((_box(x - length / 2, x + length / 2, y0, y0 + thick, 0.0, z1), False, TIRE_RGB, MAT_TIRE))
    return parts


@cache
def template(kind: str) -> Template:
    """The unit mesh of a vehicle type (car, van, truck, bus, motorcycle, bicycle) or "pedestrian"."""
    if kind in ("car", "van"):
        if kind == "car":
            body = _box(-0.5, 0.5, -0.5, 0.5, 0.17, 0.55)
            glass, roof = _cabin(-0.33, 0.22, -0.25, 0.05, 0.48, 0.4, 0.55, 1.0)
        else:
            body = _box(-0.5, 0.5, -0.5, 0.5, 0.14, 0.5)
            glass, roof = _cabin(-0.5, 0.32, -0.5, 0.22, 0.5, 0.46, 0.5, 1.0)
        parts = [(body, True, (0, 0, 0), MAT_CAR_PAINT), (glass, False, GLASS_RGB, MAT_GLASS),
                 (roof, True, (0, 0, 0), MAT_CAR_PAINT)]  # fmt: skip
        parts += _wheels((-0.32, 0.32), 0.3)
        return _assemble(parts)
    if kind == "truck":
        parts = [
            (_box(0.3, 0.5, -0.5, 0.5, 0.12, 0.62), True, (0, 0, 0), MAT_CAR_PAINT),
            (_box(0.3, 0.5, -0.48, 0.48, 0.62, 0.8), False, GLASS_RGB, MAT_GLASS),
            (_box(0.3, 0.5, -0.5, 0.5, 0.8, 0.85), True, (0, 0, 0), MAT_CAR_PAINT),
            (_box(-0.5, 0.28, -0.5, 0.5, 0.15, 1.0), False, CARGO_RGB, MAT_METAL),
        ]
        parts += _wheels((-0.35, -0.2, 0.4), 0.17)
        return _assemble(parts)
    if kind == "bus":
        parts = [
            (_box(-0.5, 0.5, -0.5, 0.5, 0.1, 0.5), True, (0, 0, 0), MAT_CAR_PAINT),
            (_box(-0.5, 0.5, -0.49, 0.49, 0.5, 0.85), False, GLASS_RGB, MAT_GLASS),
            (_box(-0.5, 0.5, -0.5, 0.5, 0.85, 1.0), True, (0, 0, 0), MAT_CAR_PAINT),
        ]
        parts += _wheels((-0.3, 0.35), 0.15)
        return _assemble(parts)
    if kind in ("motorcycle", "bicycle"):
        parts = [
            (_box(-0.5, 0.5, -0.12, 0.12, 0.0, 0.4), True, (0, 0, 0), MAT_CAR_PAINT),
            (_box(-0.2, 0.08, -0.3, 0.3, 0.4, 0.55), False, TROUSER_RGB[0], MAT_CLOTH),
            (_box(-0.2, 0.05, -0.3, 0.3, 0.55, 0.85), False, SHIRT_RGB[1], MAT_CLOTH),
            (_box(-0.15, 0.05, -0.14, 0.14, 0.86, 1.0), False, (30, 30, 30), MAT_METAL),
        ]
        return _assemble(parts)
    if kind == "pedestrian":
        parts = [  # legs, torso, head; paint marks the shirt (the per-actor colour)
            (_box(-0.2, 0.2, -0.3, -0.02, 0.0, 0.5), False, TROUSER_RGB[0], MAT_CLOTH),
            (_box(-0.2, 0.2, 0.02, 0.3, 0.0, 0.5), False, TROUSER_RGB[0], MAT_CLOTH),
            (_box(-0.28, 0.28, -0.45, 0.45, 0.5, 0.82), True, (0, 0, 0), MAT_CLOTH),
            (_box(-0.22, 0.22, -0.16, 0.16, 0.84, 1.0), False, SKIN_RGB[0], MAT_SKIN),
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


def _face_normals(t: Template) -> np.ndarray:
    """(M, 3) float64 unit face normals of a template (trimesh's)."""
    return np.asarray(trimesh.Trimesh(t.vertices, t.faces, process=False).face_normals, np.float64)


@cache
def _template_normals_of(kind: str) -> np.ndarray:
    return _face_normals(template(kind))


def _template_normals(t: Template) -> np.ndarray:
    for kind in ("car", "van", "truck", "bus", "motorcycle", "bicycle", "pedestrian"):
        if template(kind) is t:
            return _template_normals_of(kind)
    return _face_normals(t)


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


def build_actors_reference(snapshot: Snapshot, exclude_vehicle: str | None = None) -> ActorMesh:
    """Slow numpy version of :func:`build_actors` (the same mesh, group by group)."""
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


_LAMP_RANK = {"r": LAMP_RED, "u": LAMP_YELLOW, "y": LAMP_YELLOW, "Y": LAMP_YELLOW, "g": LAMP_GREEN,
              "G": LAMP_GREEN, "s": LAMP_RED}  # fmt: skip
_LAMP_ORDER = {LAMP_RED: 0, LAMP_YELLOW: 1, LAMP_GREEN: 2}
_LAMP_HEADS: dict[int, tuple[np.ndarray, dict[tuple[str, str], np.ndarray]]] = {}


def _lamps_by_lane(scene: StaticScene) -> dict[tuple[str, str], np.ndarray]:
    """(tls, lane) -> (k, 2) int64 rows (lamp index, slot), built once per scene."""
    hit = _LAMP_HEADS.get(id(scene.lamp_tls))
    if hit is not None and hit[0] is scene.lamp_tls:
        return hit[1]
    rows: dict[tuple[str, str], list[tuple[int, int]]] = {}
    for i, (tls, lane, slot) in enumerate(zip(scene.lamp_tls, scene.lamp_lane, scene.lamp_slot, strict=True)):
        rows.setdefault((str(tls), str(lane)), []).append((i, int(slot)))
    table = {k: np.array(v, dtype=np.int64).reshape(-1, 2) for k, v in rows.items()}
    _LAMP_HEADS[id(scene.lamp_tls)] = (scene.lamp_tls, table)
    return table


def lamp_states(scene: StaticScene, snapshot: Snapshot) -> np.ndarray:
    """(N,) bool: whether each lamp of ``scene`` is lit in ``snapshot``.

    A head shows the most permissive state among the links of its lane (green over yellow over
    red); states other than r / y / g / G / u (e.g. 'o', off) light nothing."""
    state_of: dict[tuple[str, str], int] = {}
    for tls, lane, st in zip(snapshot.light_tls, snapshot.light_in_lane, snapshot.light_state, strict=True):
        slot = _LAMP_RANK.get(str(st))
        if slot is None:
            continue
        key = (str(tls), str(lane))
        if key not in state_of or _LAMP_ORDER[slot] > _LAMP_ORDER[state_of[key]]:
            state_of[key] = slot
    lit = np.zeros(len(scene.lamp_tls), dtype=bool)
    heads = _lamps_by_lane(scene)
    for key, slot in state_of.items():
        rows = heads.get(key)
        if rows is not None:
            lit[rows[rows[:, 1] == slot, 0]] = True
    return lit


_LAMP_COLORS: dict[int, tuple] = {}


def lamp_colors(scene: StaticScene, snapshot: Snapshot) -> np.ndarray:
    """(N, 3) uint8 colour of each lamp of ``scene`` for ``snapshot`` (lit or dark), read-only. The
    World hands out the same (read-only) light arrays while no light changes: for those the colours
    of the last call are returned."""
    lights = (snapshot.light_tls, snapshot.light_in_lane, snapshot.light_state)
    hit = _LAMP_COLORS.get(id(scene))
    if hit is not None and hit[0] is scene and all(a is b for a, b in zip(hit[1], lights, strict=True)):
        return hit[2]
    lit = lamp_states(scene, snapshot)
    slot = scene.lamp_slot.astype(np.int64)
    colors = np.where(lit[:, None], LAMP_ON_RGB[slot], LAMP_OFF_RGB[slot]).astype(np.uint8)
    colors.setflags(write=False)
    if all(isinstance(a, np.ndarray) and not a.flags.writeable for a in lights):  # the World's (read-only)
        _LAMP_COLORS[id(scene)] = (scene, lights, colors)
    return colors


# ------------------------------------------------------------------------------- numba build

#: Vehicle kinds with their own template, in drawing order; other types use the car's template.
VEHICLE_KINDS = ("car", "van", "truck", "bus", "motorcycle", "bicycle")
_GROUP_OF_TYPE = {k: i for i, k in enumerate(VEHICLE_KINDS)}
_OTHER_GROUP = len(VEHICLE_KINDS)
_PED_GROUP = _OTHER_GROUP + 1


@dataclass(frozen=True)
class _TemplateTable:
    """All templates end to end; template ``k`` owns vertices ``v_start[k]:[k + 1]`` and faces
    ``f_start[k]:[k + 1]`` (local indices). Per face: paint, color, material, normal (float64),
    skin / legs (the pedestrian's per-person colours)."""

    vertices: np.ndarray
    faces: np.ndarray
    v_start: np.ndarray
    f_start: np.ndarray
    paint: np.ndarray
    color: np.ndarray
    material: np.ndarray
    normal: np.ndarray
    skin: np.ndarray
    legs: np.ndarray


@cache
def _template_table() -> _TemplateTable:
    kinds = (*VEHICLE_KINDS, "car", "pedestrian")  # one template per group
    ts = [template(k) for k in kinds]
    v_start = np.r_[0, np.cumsum([len(t.vertices) for t in ts])].astype(np.int64)
    f_start = np.r_[0, np.cumsum([len(t.faces) for t in ts])].astype(np.int64)
    cat = np.concatenate
    mat = cat([t.material for t in ts])
    paint = cat([t.paint for t in ts])
    ped = np.zeros(len(mat), bool)
    ped[f_start[-2] :] = True
    return _TemplateTable(
        vertices=cat([t.vertices for t in ts]).astype(np.float64),
        faces=cat([t.faces for t in ts]).astype(np.int64),
        v_start=v_start,
        f_start=f_start,
        paint=paint,
        color=np.ascontiguousarray(cat([t.color for t in ts])),
        material=mat,
        normal=cat([_template_normals_of(k) for k in kinds]),
        skin=ped & (mat == MAT_SKIN),
        legs=ped & ~paint & (mat == MAT_CLOTH),
    )


@njit(cache=True)
def _build_kernel(group, xyz, heading, size, paint_rgb, trousers, skin, t_verts, t_faces, t_vstart, t_fstart,
                  t_paint, t_color, t_mat, t_normal, t_skin, t_legs, ped_group, verts, faces, label, color, mat,
                  normal, actor, aabb, face_start):  # fmt: skip
    """Place every actor's template (scaled by its size, turned by its heading, moved to its
    position) into the output arrays, actor after actor."""
    nv = 0
    nf = 0
    for a in range(group.shape[0]):
        g = group[a]
        c, s = np.cos(heading[a]), np.sin(heading[a])
        sx, sy, sz = size[a, 0], size[a, 1], size[a, 2]
        px, py, pz = xyz[a, 0], xyz[a, 1], xyz[a, 2]
        v0, v1 = t_vstart[g], t_vstart[g + 1]
        for i in range(v0, v1):
            x = t_verts[i, 0] * sx
            y = t_verts[i, 1] * sy
            o = nv + i - v0
            verts[o, 0] = c * x - s * y + px
            verts[o, 1] = s * x + c * y + py
            verts[o, 2] = t_verts[i, 2] * sz + pz
        face_start[a] = nf
        is_ped = g == ped_group
        for j in range(t_fstart[g], t_fstart[g + 1]):
            for k in range(3):
                faces[nf, k] = t_faces[j, k] + nv
            nx, ny, nz = t_normal[j, 0] / sx, t_normal[j, 1] / sy, t_normal[j, 2] / sz
            ln = np.sqrt(nx * nx + ny * ny + nz * nz)
            nx, ny, nz = nx / ln, ny / ln, nz / ln
            normal[nf, 0] = np.float32(c * nx - s * ny)
            normal[nf, 1] = np.float32(s * nx + c * ny)
            normal[nf, 2] = np.float32(nz)
            for k in range(3):
                if is_ped and t_skin[j]:
                    color[nf, k] = skin[a, k]
                elif is_ped and t_legs[j]:
                    color[nf, k] = trousers[a, k]
                elif t_paint[j]:
                    color[nf, k] = paint_rgb[a, k]
                else:
                    color[nf, k] = t_color[j, k]
            mat[nf] = t_mat[j]
            label[nf] = 4 if is_ped else 10  # Pedestrian, Vehicle
            actor[nf] = a
            nf += 1
        nv += v1 - v0
        ac, as_ = abs(c), abs(s)
        hx = 0.5 * (ac * sx + as_ * sy)
        hy = 0.5 * (as_ * sx + ac * sy)
        aabb[a, 0, 0], aabb[a, 0, 1], aabb[a, 0, 2] = px - hx, py - hy, pz
        aabb[a, 1, 0], aabb[a, 1, 1], aabb[a, 1, 2] = px + hx, py + hy, pz + sz
    face_start[group.shape[0]] = nf


@lru_cache(maxsize=65536)
def _crc(name: str) -> int:
    return zlib.crc32(name.encode())


def build_actors(snapshot: Snapshot, exclude_vehicle: str | None = None) -> ActorMesh:
    """The vehicles and pedestrians of ``snapshot`` as one mesh (labels Vehicle 10, Pedestrian 4);
    the vehicle ``exclude_vehicle`` (e.g. the ego, when a snapshot holds it) is left out.

    Actors come in template groups (car, van, truck, bus, motorcycle, bicycle, other vehicle types
    drawn as cars, pedestrians), in snapshot order within a group."""
    group = np.array([_GROUP_OF_TYPE.get(str(t), _OTHER_GROUP) for t in snapshot.vehicle_types], np.int64)
    if exclude_vehicle is not None and len(group):
        group[np.asarray(snapshot.vehicle_ids).astype(str).reshape(-1) == exclude_vehicle] = -1
    order = np.argsort(group, kind="stable")
    order = order[group[order] >= 0]
    n_veh, n_ped = len(order), len(snapshot.pedestrian_ids)
    n = n_veh + n_ped
    if n == 0:
        return build_actors_reference(snapshot, exclude_vehicle)
    xyz = np.empty((n, 3))
    heading = np.empty(n)
    size = np.empty((n, 3))
    paint = np.zeros((n, 3), np.uint8)
    trousers = np.zeros((n, 3), np.uint8)
    skin = np.zeros((n, 3), np.uint8)
    groups = np.empty(n, np.int64)
    if n_veh:
        xyz[:n_veh] = np.asarray(snapshot.vehicle_xyz, np.float64).reshape(-1, 3)[order]
        heading[:n_veh] = np.asarray(snapshot.vehicle_heading, np.float64).reshape(-1)[order]
        size[:n_veh] = np.asarray(snapshot.vehicle_size, np.float64).reshape(-1, 3)[order]
        paint[:n_veh] = np.asarray(snapshot.vehicle_color, np.uint8).reshape(-1, 3)[order]
        groups[:n_veh] = group[order]
    if n_ped:
        h = np.array([_crc(str(i)) for i in np.asarray(snapshot.pedestrian_ids).reshape(-1)], np.uint32)
        xyz[n_veh:] = np.asarray(snapshot.pedestrian_xyz, np.float64).reshape(-1, 3)
        heading[n_veh:] = np.asarray(snapshot.pedestrian_heading, np.float64).reshape(-1)
        size[n_veh:] = np.asarray(snapshot.pedestrian_size, np.float64).reshape(-1, 3)
        paint[n_veh:] = SHIRT_RGB[h % len(SHIRT_RGB)]
        trousers[n_veh:] = TROUSER_RGB[(h // 16) % len(TROUSER_RGB)]
        skin[n_veh:] = SKIN_RGB[(h // 256) % len(SKIN_RGB)]
        groups[n_veh:] = _PED_GROUP
    t = _template_table()
    nv = int(np.sum(np.diff(t.v_start)[groups]))
    nf = int(np.sum(np.diff(t.f_start)[groups]))
    verts = np.empty((nv, 3))
    faces = np.empty((nf, 3), np.int64)
    label = np.empty(nf, np.uint8)
    color = np.empty((nf, 3), np.uint8)
    mat = np.empty(nf, np.uint8)
    normal = np.empty((nf, 3), np.float32)
    actor = np.empty(nf, np.int32)
    aabb = np.empty((n, 2, 3))
    face_start = np.empty(n + 1, np.int64)
    _build_kernel(groups, xyz, heading, size, paint, trousers, skin, t.vertices, t.faces, t.v_start, t.f_start,
                  t.paint, t.color, t.material, t.normal, t.skin, t.legs, _PED_GROUP, verts, faces, label, color,
                  mat, normal, actor, aabb, face_start)  # fmt: skip
    return ActorMesh(verts, faces, label, color, mat, normal, actor, aabb, face_start, faces.astype(np.int32))

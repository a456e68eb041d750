"""The static scene of a town: one triangle soup with per-face attributes, chunked spatially.

Built once per town from ``MapInfo`` (lanes, markings, junctions) and its scenery (buildings, trees,
poles, signs, traffic-light poles), cached in-process (``load_scene``) and on disk in the user's
cache folder (keyed by town, ``GEOMETRY_VERSION``, the town's source files and the code that builds it).

The geometry is built through trimesh: buildings are ``trimesh.creation.extrude_polygon`` of their
footprints, junctions and walking areas ``triangulate_polygon`` (both with the earcut engine), poles,
trunks and sign plates ``cylinder``, arms and light housings ``box``, tree crowns ``icosphere``, each
placed by a 4 x 4 transform, and the face normals are trimesh's; lanes, markings and sidewalks are
strips along their polylines and curbs walls along them (trimesh has no such primitive).

Heights (world z, metres): terrain -0.02, road 0, paint 0.02 above the surface it lies on,
sidewalks 0.15 with curb side faces. Winding: every face is counter-clockwise seen from the side a
camera can see it from (closed solids wound outwards, flat ground-level surfaces facing up, curbs
facing away from their sidewalk, lamps facing the traffic), so the rasterizer culls back faces.
Faces are grouped by the ``CHUNK_M`` grid cell holding their centroid; each chunk's vertices and
faces are contiguous and its faces index its own vertices (chunk-local indices), so a camera can
skip whole chunks outside its frustum.
"""

from __future__ import annotations

import hashlib
import logging
import os
import zlib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import shapely
import trimesh
from shapely.geometry.polygon import orient

from sumodrive.harness.maps.mapinfo import LANE_CROSSING, LANE_DRIVE, LANE_SIDEWALK, LANE_WALKINGAREA, MapInfo, load_map
from sumodrive.render import labels as L
from sumodrive.render.jit import user_cache_dir

log = logging.getLogger(__name__)

#: Bumped whenever the static geometry changes (invalidates the disk cache). 3: solids and flat
#: polygons built through trimesh (extrude_polygon / triangulate_polygon, box, cylinder, icosphere).
GEOMETRY_VERSION = 3
CHUNK_M = 50.0  # [m] side of a chunk's grid cell
MAX_SEGMENT_M = 8.0  # [m] long polylines are split so that faces stay inside one chunk

TERRAIN_Z_M = -0.02
ROAD_Z_M = 0.0
PAINT_DZ_M = 0.02
SIDEWALK_Z_M = 0.15
DASH_ON_M, DASH_OFF_M = 3.0, 3.0

# Material ids (the shading picks a procedural texture by material).
MAT_ASPHALT, MAT_PAINT, MAT_CONCRETE, MAT_CURB, MAT_GRASS, MAT_BARK, MAT_LEAVES, MAT_METAL = range(8)
MAT_ROOF, MAT_GLASS, MAT_LAMP, MAT_CAR_PAINT, MAT_TIRE, MAT_CLOTH, MAT_SKIN, MAT_SIGN = range(8, 16)
MAT_FACADE0 = 16  # facade style k has material MAT_FACADE0 + k
N_FACADE_STYLES = 6
N_MATERIALS = MAT_FACADE0 + N_FACADE_STYLES

FACADE_COLORS = np.array(
    [(196, 180, 150), (150, 80, 60), (150, 150, 148), (215, 212, 200), (135, 110, 85), (120, 140, 160)],
    dtype=np.uint8,
)
ASPHALT_RGB = (72, 72, 75)
CONCRETE_RGB = (172, 168, 160)
CURB_RGB = (150, 148, 144)
GRASS_RGB = (92, 122, 58)
WHITE_PAINT_RGB = (228, 228, 222)
YELLOW_PAINT_RGB = (225, 185, 40)
BARK_RGB = (88, 64, 44)
METAL_RGB = (95, 98, 102)
HOUSING_RGB = (35, 38, 36)
SIGN_RED_RGB = (190, 25, 30)

#: Lamp slots of a traffic-light head, top to bottom.
LAMP_RED, LAMP_YELLOW, LAMP_GREEN = 0, 1, 2


@dataclass(frozen=True)
class StaticScene:
    """A town's static triangles, grouped into ``C`` chunks.

    vertices (V, 3) float64 world metres; faces (F, 3) int32 chunk-local vertex indices (add
    ``chunk_vert_start[chunk]``); chunk ``c`` owns vertices ``chunk_vert_start[c]:[c + 1]`` and faces
    ``chunk_face_start[c]:[c + 1]`` (both (C + 1,) int64); chunk_aabb (C, 2, 3) min / max corner.
    Per face: label (F,) uint8 CARLA id, color (F, 3) uint8 base RGB, material (F,) uint8,
    normal (F, 3) float32 unit right-handed normal, lamp (F,) int32 index into the lamp table or -1.
    Lamps (N,): lamp_tls str, lamp_lane str (the lane the head controls), lamp_slot int8 (0 red,
    1 yellow, 2 green).
    """

    town: str
    vertices: np.ndarray
    faces: np.ndarray
    chunk_vert_start: np.ndarray
    chunk_face_start: np.ndarray
    chunk_aabb: np.ndarray
    label: np.ndarray
    color: np.ndarray
    material: np.ndarray
    normal: np.ndarray
    lamp: np.ndarray
    lamp_tls: np.ndarray
    lamp_lane: np.ndarray
    lamp_slot: np.ndarray

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])

    @property
    def n_chunks(self) -> int:
        return int(self.chunk_aabb.shape[0])

    def global_faces(self) -> np.ndarray:
        """(F, 3) int64 faces indexing ``vertices`` directly."""
        counts = np.diff(self.chunk_face_start)
        offs = np.repeat(self.chunk_vert_start[:-1], counts)
        return self.faces.astype(np.int64) + offs[:, None]


# ----------------------------------------------------------------------------------- mesh pieces
#
# Closed solids and flat polygons come from trimesh (``trimesh.creation``: extrude_polygon and
# triangulate_polygon with the earcut engine, box, cylinder, icosphere), placed by 4 x 4 transforms;
# face normals are trimesh's. Hand-written stays only what trimesh has no primitive for: strips
# (mitred ribbons along a polyline: lanes, markings, sidewalks), walls along an open polyline (curbs),
# the dash pattern, the terrain grid (one quad per chunk cell) and the chunking.

_EARCUT = "earcut"  # trimesh's triangulation engine (mapbox-earcut)


class MeshBuilder:
    """Accumulates meshes with per-face attributes; ``arrays()`` concatenates them."""

    def __init__(self) -> None:
        self._verts: list[np.ndarray] = []
        self._faces: list[np.ndarray] = []
        self._label: list[np.ndarray] = []
        self._color: list[np.ndarray] = []
        self._mat: list[np.ndarray] = []
        self._lamp: list[np.ndarray] = []
        self._n = 0

    def add(self, mesh, label, color, material, lamp=-1, transform=None) -> None:
        """Add ``mesh``, a ``trimesh.Trimesh`` or a pair (vertices (n, 3), local faces (m, 3)), moved by
        the 4 x 4 ``transform`` if given; attributes scalar or per face (m, ...)."""
        if isinstance(mesh, trimesh.Trimesh):
            verts, faces = mesh.vertices, mesh.faces
        else:
            verts, faces = mesh
        verts = np.asarray(verts, dtype=np.float64).reshape(-1, 3)
        faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
        m = faces.shape[0]
        if m == 0:
            return
        if transform is not None:
            verts = trimesh.transform_points(verts, transform)
            if trimesh.transformations.flips_winding(transform):
                faces = faces[:, ::-1]
        self._verts.append(verts)
        self._faces.append(faces + self._n)
        self._n += verts.shape[0]
        self._label.append(np.broadcast_to(np.asarray(label, np.uint8), (m,)))
        self._color.append(np.broadcast_to(np.asarray(color, np.uint8), (m, 3)))
        self._mat.append(np.broadcast_to(np.asarray(material, np.uint8), (m,)))
        self._lamp.append(np.broadcast_to(np.asarray(lamp, np.int32), (m,)))

    def arrays(self):
        """vertices (V, 3), faces (F, 3) int64, label (F,), color (F, 3), material (F,), lamp (F,)."""
        if not self._faces:
            return (np.zeros((0, 3)), np.zeros((0, 3), np.int64), np.zeros(0, np.uint8),
                    np.zeros((0, 3), np.uint8), np.zeros(0, np.uint8), np.zeros(0, np.int32))  # fmt: skip
        return (
            np.concatenate(self._verts),
            np.concatenate(self._faces),
            np.concatenate(self._label),
            np.concatenate(self._color),
            np.concatenate(self._mat),
            np.concatenate(self._lamp),
        )


def face_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(F, 3) float32 unit right-handed face normals, trimesh's (zero for degenerate faces)."""
    return trimesh.Trimesh(vertices, faces, process=False).face_normals.astype(np.float32)


def placement(xyz, scale=(1.0, 1.0, 1.0), yaw_rad: float = 0.0) -> np.ndarray:
    """4 x 4 transform: scale by ``scale (3,)``, turn by ``yaw_rad`` about +z, move to ``xyz (3,)``."""
    t = trimesh.transformations.rotation_matrix(yaw_rad, (0.0, 0.0, 1.0)) @ np.diag([*scale, 1.0])
    t[:3, 3] = xyz
    return t


def facing(xyz, normal_xy, scale=(1.0, 1.0, 1.0)) -> np.ndarray:
    """4 x 4 transform into an upright plane at ``xyz (3,)`` that faces the horizontal direction
    ``normal_xy (2,)``: local +z goes to the normal, +y up, +x to the right seen from the front
    (right-handed, so a mesh facing +z ends up facing ``normal_xy``); ``scale`` first."""
    n = np.array([normal_xy[0], normal_xy[1], 0.0]) / np.hypot(normal_xy[0], normal_xy[1])
    up = np.array([0.0, 0.0, 1.0])
    t = np.eye(4)
    t[:3, :3] = np.column_stack([np.cross(up, n), up, n]) @ np.diag(scale)
    t[:3, 3] = xyz
    return t


def flat_polygon(poly: np.ndarray, z_m: float) -> trimesh.Trimesh:
    """Simple polygon ``poly (n, 2)`` at height ``z_m`` triangulated by trimesh (earcut), every face
    facing up (+z)."""
    p = np.asarray(poly, dtype=np.float64)
    if len(np.unique(p, axis=0)) < 3:
        return trimesh.Trimesh()
    v2, f = trimesh.creation.triangulate_polygon(shapely.Polygon(p), engine=_EARCUT)
    v = np.column_stack([v2, np.full(len(v2), z_m)])
    f = np.asarray(f, dtype=np.int64).reshape(-1, 3)
    down = trimesh.Trimesh(v, f, process=False).face_normals[:, 2] < 0.0
    f[down] = f[down][:, ::-1]
    mesh = trimesh.Trimesh(v, f, process=False)
    mesh.remove_unreferenced_vertices()  # the ring's closing point
    return mesh


def extrusion(poly: np.ndarray, z0_m: float, z1_m: float, bottom: bool = False) -> trimesh.Trimesh:
    """Prism over ``poly (n, 2)`` from ``z0_m`` up to ``z1_m``: ``trimesh.creation.extrude_polygon``
    (earcut caps, wound outwards); without ``bottom`` its bottom cap is left out (it stands on the
    ground, where no camera sees it)."""
    mesh = trimesh.creation.extrude_polygon(shapely.Polygon(np.asarray(poly, dtype=np.float64)), z1_m - z0_m,
                                            transform=trimesh.transformations.translation_matrix((0.0, 0.0, z0_m)),
                                            engine=_EARCUT, process=False)  # fmt: skip
    v, f = mesh.vertices.copy(), mesh.faces
    top = v[:, 2] > 0.5 * (z0_m + z1_m)
    v[:, 2] = np.where(top, z1_m, z0_m)  # exactly at the two heights (z1 - z0 + z0 may round)
    if not bottom:  # the bottom cap: the faces lying in z = z0
        f = f[~np.all(~top[f], axis=1)]
    return trimesh.Trimesh(v, f, process=False)


@lru_cache(maxsize=1)
def unit_box() -> trimesh.Trimesh:
    """``trimesh.creation.box`` of [-0.5, 0.5]^2 x [0, 1] (bottom face centred on the origin)."""
    return trimesh.creation.box(bounds=((-0.5, -0.5, 0.0), (0.5, 0.5, 1.0)))


def box_placement(center, size, yaw_rad: float = 0.0) -> np.ndarray:
    """The transform of :func:`unit_box` to a box whose bottom face is centred on ``center (3,)``, of
    ``size (3,)`` (length along ``yaw_rad``, width, height)."""
    return placement(center, size, yaw_rad)


@lru_cache(maxsize=8)
def unit_cylinder(sections: int, bottom: bool = False) -> trimesh.Trimesh:
    """``trimesh.creation.cylinder`` of radius 1 from z = 0 to 1 with ``sections`` sides, its rim
    vertices at angles (k + 0.5) 2 pi / sections (a flat side faces +x); without ``bottom`` its
    bottom cap is left out (posts and trunks stand on the ground)."""
    tf = trimesh.transformations.rotation_matrix(np.pi / sections, (0.0, 0.0, 1.0))
    tf[2, 3] = 0.5
    mesh = trimesh.creation.cylinder(radius=1.0, height=1.0, sections=sections, transform=tf)
    if not bottom:
        mesh.update_faces(mesh.face_normals[:, 2] > -0.5)
        mesh.remove_unreferenced_vertices()
    return mesh


def post_placement(x_m: float, y_m: float, radius_m: float, z0_m: float, z1_m: float) -> np.ndarray:
    """The transform of :func:`unit_cylinder` to an upright post of ``radius_m`` at (x, y), z0 to z1."""
    return placement((x_m, y_m, z0_m), (radius_m, radius_m, z1_m - z0_m))


@lru_cache(maxsize=1)
def tree_crown() -> trimesh.Trimesh:
    """Unit ``trimesh.creation.icosphere(1)`` (42 vertices, 80 faces), its vertices numbered the
    classic way: the icosahedron's 12 vertices, then the edge midpoints in the order the edges first
    appear in the icosahedron's faces. Each tree jitters the vertices with its own draws, so the
    crowns depend on this numbering, which is not trimesh's internal one."""
    base = trimesh.creation.icosahedron()
    ico = trimesh.creation.icosphere(subdivisions=1, radius=1.0)
    edges = base.edges  # (a, b), (b, c), (c, a) of each face, face after face
    _, first = np.unique(np.sort(edges, axis=1), axis=0, return_index=True)
    mid = base.vertices[edges[np.sort(first)]].sum(axis=1)
    want = np.vstack([base.vertices, mid / np.linalg.norm(mid, axis=1, keepdims=True)])
    order = np.linalg.norm(ico.vertices[None, :, :] - want[:, None, :], axis=2).argmin(axis=1)
    if len(want) != len(ico.vertices) or len(np.unique(order)) != len(order):
        raise RuntimeError("unexpected trimesh icosphere")
    new_index = np.empty(len(order), np.int64)
    new_index[order] = np.arange(len(order))
    return trimesh.Trimesh(ico.vertices[order], new_index[ico.faces], process=False)


def densify(polyline: np.ndarray, max_seg_m: float = MAX_SEGMENT_M) -> np.ndarray:
    """Insert points so that no segment of ``polyline (n, 2)`` is longer than ``max_seg_m``."""
    p = np.asarray(polyline, dtype=np.float64)
    keep = np.r_[True, np.hypot(*np.diff(p, axis=0).T) > 1e-6]
    p = p[keep]
    if len(p) < 2:
        return p
    out = [p[:1]]
    for a, b in zip(p[:-1], p[1:], strict=True):
        k = max(1, int(np.ceil(np.hypot(*(b - a)) / max_seg_m)))
        t = (np.arange(1, k + 1) / k)[:, None]
        out.append(a + (b - a) * t)
    return np.concatenate(out)


def _vertex_normals(p: np.ndarray) -> np.ndarray:
    """Left normals (n, 2) at each vertex of a polyline, mitred (scaled by 1 / cos of half angle)."""
    d = np.diff(p, axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)
    seg_n = np.stack([-d[:, 1], d[:, 0]], axis=1)  # (n-1, 2)
    vn = np.zeros_like(p)
    vn[:-1] += seg_n
    vn[1:] += seg_n
    vn /= np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-12)
    # mitre: project onto the adjacent segment normal
    adj = np.vstack([seg_n[:1], seg_n])  # normal of the segment ending at each vertex
    cos = np.clip(np.einsum("ij,ij->i", vn, adj), 0.5, 1.0)
    return vn / cos[:, None]


def strip(polyline: np.ndarray, width_m: float, z_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Flat quad strip of ``width_m`` centred on ``polyline (n, 2)`` at height ``z_m`` (hand-written:
    trimesh has no mitred ribbon along a polyline).

    Returns vertices (2n, 3) (left edge then right edge per point) and faces (2(n-1), 3), facing up."""
    p = np.asarray(polyline, dtype=np.float64)
    n = len(p)
    nrm = _vertex_normals(p) * (width_m / 2.0)
    left, right = p + nrm, p - nrm
    v = np.empty((2 * n, 3))
    v[0::2, :2], v[1::2, :2] = left, right
    v[:, 2] = z_m
    i = 2 * np.arange(n - 1)
    faces = np.concatenate([np.stack([i, i + 1, i + 3], 1), np.stack([i, i + 3, i + 2], 1)])
    # face up, also where a sharp turn folds the strip over
    a, b, c = (v[faces[:, k], :2] for k in range(3))
    down = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]) < 0.0
    faces[down] = faces[down][:, ::-1]
    return v, faces


def wall(polyline: np.ndarray, z0_m: float, z1_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Vertical quads along ``polyline (n, 2)`` from ``z0_m`` to ``z1_m``: (2n, 3), (2(n-1), 3), facing
    right of the direction of travel (outwards round a counter-clockwise ring). Hand-written: curbs
    run along open polylines, which trimesh cannot extrude."""
    p = np.asarray(polyline, dtype=np.float64)
    n = len(p)
    v = np.empty((2 * n, 3))
    v[0::2, :2], v[1::2, :2] = p, p
    v[0::2, 2], v[1::2, 2] = z0_m, z1_m
    i = 2 * np.arange(n - 1)
    faces = np.concatenate([np.stack([i, i + 2, i + 3], 1), np.stack([i, i + 3, i + 1], 1)])
    return v, faces


def dashes(polyline: np.ndarray, on_m: float, off_m: float, phase_m: float = 0.0) -> list[np.ndarray]:
    """Pieces of ``polyline (n, 2)`` that are painted in an on/off dash pattern."""
    p = np.asarray(polyline, dtype=np.float64)
    d = np.r_[0.0, np.cumsum(np.hypot(*np.diff(p, axis=0).T))]
    out = []
    s = phase_m
    while s < d[-1]:
        e = min(s + on_m, d[-1])
        if e - s > 0.2:
            inner = p[(d > s) & (d < e)]
            a = np.array([np.interp(s, d, p[:, 0]), np.interp(s, d, p[:, 1])])
            b = np.array([np.interp(e, d, p[:, 0]), np.interp(e, d, p[:, 1])])
            out.append(np.vstack([a, inner, b]))
        s += on_m + off_m
    return out


# ----------------------------------------------------------------------------------- the town


def _add_roads(mb: MeshBuilder, m: MapInfo) -> None:
    for ln in m.lanes:
        if ln.kind == LANE_DRIVE:
            mb.add(strip(densify(ln.shape), ln.width_m, ROAD_Z_M), L.ROAD, ASPHALT_RGB, MAT_ASPHALT)
    for j in m.junctions:
        if len(j.polygon) >= 3:
            mb.add(flat_polygon(j.polygon, ROAD_Z_M), L.ROAD, ASPHALT_RGB, MAT_ASPHALT)


def _add_sidewalks(mb: MeshBuilder, m: MapInfo) -> None:
    for ln in m.lanes:
        if ln.kind == LANE_SIDEWALK:
            p = densify(ln.shape)
            v, f = strip(p, ln.width_m, SIDEWALK_Z_M)
            mb.add((v, f), L.SIDEWALK, CONCRETE_RGB, MAT_CONCRETE)
            # curbs face away from the sidewalk: the left edge is walked backwards
            for edge in (v[0::2, :2][::-1], v[1::2, :2]):
                mb.add(wall(edge, ROAD_Z_M - 0.02, SIDEWALK_Z_M), L.SIDEWALK, CURB_RGB, MAT_CURB)
        elif ln.kind == LANE_WALKINGAREA and len(ln.shape) >= 3:
            mb.add(flat_polygon(ln.shape, SIDEWALK_Z_M), L.SIDEWALK, CONCRETE_RGB, MAT_CONCRETE)
            # the curb round it, counter-clockwise so that it faces outwards
            ring = np.asarray(orient(shapely.Polygon(ln.shape), sign=1.0).exterior.coords)
            mb.add(wall(densify(ring), ROAD_Z_M - 0.02, SIDEWALK_Z_M), L.SIDEWALK, CURB_RGB, MAT_CURB)


def _add_markings(mb: MeshBuilder, m: MapInfo) -> None:
    z = ROAD_Z_M + PAINT_DZ_M
    for mk in m.markings:
        color = YELLOW_PAINT_RGB if mk.kind == "solid_yellow" else WHITE_PAINT_RGB
        pieces = dashes(mk.polyline, DASH_ON_M, DASH_OFF_M) if mk.kind == "dashed_white" else [mk.polyline]
        for piece in pieces:
            mb.add(strip(densify(piece), mk.width_m, z), L.ROAD_LINE, color, MAT_PAINT)
    for ln in m.lanes:  # zebra crossings: bars along the traffic, repeated along the walk
        if ln.kind == LANE_CROSSING:
            for piece in dashes(ln.shape, 0.5, 0.55, phase_m=0.6):
                mb.add(strip(piece, ln.width_m * 0.8, z), L.ROAD_LINE, WHITE_PAINT_RGB, MAT_PAINT)


def _add_terrain(mb: MeshBuilder, m: MapInfo) -> None:
    """A grid with one quad per chunk cell (hand-written: trimesh has no subdivided plane)."""
    x0, y0, x1, y1 = m.bounds
    xs = np.r_[np.arange(x0, x1, CHUNK_M), x1]
    ys = np.r_[np.arange(y0, y1, CHUNK_M), y1]
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    v = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, TERRAIN_Z_M)])
    nx, ny = len(xs), len(ys)
    i, j = np.meshgrid(np.arange(nx - 1), np.arange(ny - 1), indexing="ij")
    a = (i * ny + j).ravel()
    f = np.concatenate([np.stack([a, a + ny, a + ny + 1], 1), np.stack([a, a + ny + 1, a + 1], 1)])
    mb.add((v, f), L.TERRAIN, GRASS_RGB, MAT_GRASS)


def _add_buildings(mb: MeshBuilder, m: MapInfo) -> None:
    for footprint, height_m, style in m.scenery.buildings:
        style = int(style) % N_FACADE_STYLES
        mesh = extrusion(footprint, TERRAIN_Z_M, height_m)
        side = np.ptp(mesh.vertices[mesh.faces][:, :, 2], axis=1) > 0.0  # the walls; the rest is the roof
        col = FACADE_COLORS[style]
        roof = (np.asarray(col, float) * 0.55 + 40).astype(np.uint8)
        colors = np.where(side[:, None], col[None, :], roof[None, :])
        mats = np.where(side, MAT_FACADE0 + style, MAT_ROOF)
        mb.add(mesh, L.BUILDING, colors, mats)


def _add_trees(mb: MeshBuilder, m: MapInfo, rng: np.random.Generator) -> None:
    trees = m.scenery.trees
    if not len(trees):
        return
    crown_mesh = tree_crown()
    sv = crown_mesh.vertices
    trunk_mesh = unit_cylinder(6)
    for x, y, h, crown, trunk in trees:
        cz = h - crown * 0.95
        mb.add(trunk_mesh, L.VEGETATION, BARK_RGB, MAT_BARK, transform=post_placement(x, y, trunk, TERRAIN_Z_M, cz))
        jitter = 1.0 + 0.12 * rng.uniform(-1.0, 1.0, (len(sv), 1))
        cv = sv * jitter * (crown, crown, crown * 1.1) + (x, y, cz)
        shade = rng.uniform(0.8, 1.15)
        green = np.clip(np.array([62, 98, 40]) * shade, 0, 255).astype(np.uint8)
        mb.add((cv, crown_mesh.faces), L.VEGETATION, green, MAT_LEAVES)


def _nearest_road_dir(m: MapInfo, xy: np.ndarray) -> np.ndarray:
    """(P, 2) unit vectors from each point of ``xy (P, 2)`` to the nearest drivable centreline."""
    a, b = m.seg_a, m.seg_b
    ab = b - a
    t = np.einsum("psk,sk->ps", xy[:, None, :] - a[None], ab) / np.maximum(np.einsum("sk,sk->s", ab, ab), 1e-12)
    proj = a[None] + ab[None] * np.clip(t, 0.0, 1.0)[..., None]  # (P, S, 2)
    d = np.linalg.norm(proj - xy[:, None, :], axis=2)
    k = np.argmin(d, axis=1)
    vec = proj[np.arange(len(xy)), k] - xy
    return vec / np.maximum(np.linalg.norm(vec, axis=1, keepdims=True), 1e-9)


def _add_poles(mb: MeshBuilder, m: MapInfo) -> None:
    poles = m.scenery.poles
    if not len(poles):
        return
    dirs = _nearest_road_dir(m, poles[:, :2])
    post, box = unit_cylinder(6), unit_box()
    for (x, y, h, r), (dx, dy) in zip(poles, dirs, strict=True):
        mb.add(post, L.POLE, METAL_RGB, MAT_METAL, transform=post_placement(x, y, r, TERRAIN_Z_M, h))
        yaw = float(np.arctan2(dy, dx))
        arm = 1.8
        tf = box_placement((x + dx * arm / 2, y + dy * arm / 2, h - 0.25), (arm, 0.1, 0.1), yaw)
        mb.add(box, L.POLE, METAL_RGB, MAT_METAL, transform=tf)
        tf = box_placement((x + dx * arm, y + dy * arm, h - 0.4), (0.6, 0.3, 0.18), yaw)
        mb.add(box, L.POLE, METAL_RGB, MAT_METAL, transform=tf)


@lru_cache(maxsize=1)
def _lamp_square() -> trimesh.Trimesh:
    """The unit square [-1, 1]^2 at z = 0 facing +z (a lamp face before :func:`facing` places it)."""
    return flat_polygon(np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]), 0.0)


def _light_head(mb: MeshBuilder, base_xyz, heading_rad: float, lamp0: int) -> None:
    """A traffic-light housing whose front faces traffic arriving along ``heading_rad``, with three
    lamp faces ``lamp0 .. lamp0 + 2`` (red, yellow, green, top to bottom) on its front."""
    x, y, z = base_xyz
    mb.add(unit_box(), L.TRAFFIC_LIGHT, HOUSING_RGB, MAT_METAL, transform=box_placement((x, y, z), (0.3, 0.4, 1.0),
                                                                                       heading_rad))  # fmt: skip
    fwd = np.array([np.cos(heading_rad), np.sin(heading_rad)])  # the traffic's direction
    front = np.array([x, y]) - fwd * 0.16
    half = 0.12
    for slot in range(3):
        zc = z + 0.8 - 0.3 * slot
        # facing -fwd, towards the arriving traffic
        tf = facing((front[0], front[1], zc), -fwd, (half, half, 1.0))
        mb.add(_lamp_square(), L.TRAFFIC_LIGHT, (40, 40, 40), MAT_LAMP, lamp=lamp0 + slot, transform=tf)


def _add_traffic_lights(mb: MeshBuilder, m: MapInfo):
    """Poles with an arm over the lanes and one head per controlled lane; returns the lamp table."""
    lamp_tls, lamp_lane, lamp_slot = [], [], []
    post = unit_cylinder(8)
    arm_z = 5.6
    for lp in m.scenery.light_poles:
        x, y, h = float(lp["x"]), float(lp["y"]), float(lp["heading_rad"])
        c, s = np.cos(h), np.sin(h)
        left = np.array([-s, c])
        mb.add(post, L.POLE, METAL_RGB, MAT_METAL, transform=post_placement(x, y, 0.13, TERRAIN_Z_M, arm_z + 0.2))
        arm = float(lp["arm_m"]) + 0.4
        mid = np.array([x, y]) + left * arm / 2
        tf = box_placement((mid[0], mid[1], arm_z), (arm, 0.14, 0.14), h + np.pi / 2)
        mb.add(unit_box(), L.POLE, METAL_RGB, MAT_METAL, transform=tf)
        heads = []
        for lane_id in lp["lanes"]:
            end = m.lane(lane_id).shape[-1]
            along = float(np.dot(end - (x, y), left))
            p = np.array([x, y]) + left * along
            heads.append(((p[0], p[1], arm_z - 1.05), lane_id))
        if lp["lanes"]:  # a second head on the post, at eye height, for the nearest lane
            heads.append(((x - c * 0.05, y - s * 0.05, 2.4), lp["lanes"][0]))
        for xyz, lane_id in heads:
            lamp0 = len(lamp_tls)
            _light_head(mb, xyz, h, lamp0)
            for slot in (LAMP_RED, LAMP_YELLOW, LAMP_GREEN):
                lamp_tls.append(str(lp["tls"]))
                lamp_lane.append(lane_id)
                lamp_slot.append(slot)
    return (
        np.asarray(lamp_tls, dtype=str).reshape(-1),
        np.asarray(lamp_lane, dtype=str).reshape(-1),
        np.asarray(lamp_slot, dtype=np.int8).reshape(-1),
    )


def _add_signs(mb: MeshBuilder, m: MapInfo) -> None:
    post, plate = unit_cylinder(6), unit_cylinder(8, bottom=True)
    for x, y, h in m.scenery.signs:
        mb.add(post, L.POLE, METAL_RGB, MAT_METAL, transform=post_placement(x, y, 0.04, TERRAIN_Z_M, 2.45))
        fwd = np.array([np.cos(h), np.sin(h)])
        # an octagonal plate 3 cm thick in the upright plane facing the arriving traffic (-fwd): its
        # front at 6 cm before the post, its back 3 cm behind that
        back = np.array([x, y]) - fwd * 0.03
        tf = facing((back[0], back[1], 2.1), -fwd, (0.4, 0.4, 0.03))
        mb.add(plate, L.TRAFFIC_SIGN, SIGN_RED_RGB, MAT_SIGN, transform=tf)


def chunk_soup(verts, faces, chunk_m: float = CHUNK_M, origin=(0.0, 0.0)):
    """Group faces by the grid cell of their centroid.

    Returns (order (F,) the face permutation, vertices (V', 3), local faces (F, 3) int32,
    chunk_vert_start (C + 1,), chunk_face_start (C + 1,), chunk_aabb (C, 2, 3))."""
    cen = verts[faces].mean(axis=1)
    cell = np.floor((cen[:, :2] - np.asarray(origin)) / chunk_m).astype(np.int64)
    cell -= cell.min(axis=0)
    key = cell[:, 0] * (cell[:, 1].max() + 1) + cell[:, 1]
    order = np.argsort(key, kind="stable")
    key, faces = key[order], faces[order]
    uniq, chunk_of_face = np.unique(key, return_inverse=True)
    n_v = verts.shape[0]
    vkey = chunk_of_face[:, None].astype(np.int64) * n_v + faces  # (F, 3) sorted by chunk
    ukey, inv = np.unique(vkey.ravel(), return_inverse=True)
    new_verts = verts[ukey % n_v]
    vchunk = ukey // n_v
    n_c = len(uniq)
    vstart = np.searchsorted(vchunk, np.arange(n_c + 1))
    fstart = np.searchsorted(chunk_of_face, np.arange(n_c + 1))
    local = inv.reshape(-1, 3) - vstart[chunk_of_face][:, None]
    aabb = np.empty((n_c, 2, 3))
    for c in range(n_c):
        pv = new_verts[vstart[c] : vstart[c + 1]]
        aabb[c, 0], aabb[c, 1] = pv.min(axis=0), pv.max(axis=0)
    return order, new_verts, local.astype(np.int32), vstart.astype(np.int64), fstart.astype(np.int64), aabb


def build_scene(m: MapInfo) -> StaticScene:
    """Build the static scene of a town (deterministic: its only randomness is seeded by the town)."""
    rng = np.random.default_rng(zlib.crc32(m.town.encode()))
    mb = MeshBuilder()
    _add_terrain(mb, m)
    _add_roads(mb, m)
    _add_sidewalks(mb, m)
    _add_markings(mb, m)
    _add_buildings(mb, m)
    _add_trees(mb, m, rng)
    _add_poles(mb, m)
    lamps = _add_traffic_lights(mb, m)
    _add_signs(mb, m)
    verts, faces, label, color, mat, lamp = mb.arrays()
    normal = face_normals(verts, faces)
    good = np.linalg.norm(normal, axis=1) > 0.5
    faces, label, color, mat, lamp, normal = faces[good], label[good], color[good], mat[good], lamp[good], normal[good]
    order, v2, local, vstart, fstart, aabb = chunk_soup(verts, faces, origin=m.bounds[:2])
    return StaticScene(
        town=m.town,
        vertices=v2,
        faces=local,
        chunk_vert_start=vstart,
        chunk_face_start=fstart,
        chunk_aabb=aabb,
        label=np.ascontiguousarray(label[order]),
        color=np.ascontiguousarray(color[order]),
        material=np.ascontiguousarray(mat[order]),
        normal=np.ascontiguousarray(normal[order]),
        lamp=np.ascontiguousarray(lamp[order]),
        lamp_tls=lamps[0],
        lamp_lane=lamps[1],
        lamp_slot=lamps[2],
    )


# ----------------------------------------------------------------------------------- caching

_FIELDS = ("vertices", "faces", "chunk_vert_start", "chunk_face_start", "chunk_aabb", "label", "color",
           "material", "normal", "lamp", "lamp_tls", "lamp_lane", "lamp_slot")  # fmt: skip


def cache_dir() -> Path:
    """The user cache folder for scenes (``$SUMODRIVE_CACHE`` or ``$XDG_CACHE_HOME/sumodrive``)."""
    return user_cache_dir()


#: The code a static scene is built by: a change to any of these files makes a new cache key, so a
#: scene built by other code is never served (``GEOMETRY_VERSION`` alone relied on a manual bump).
SCENE_CODE = (Path(__file__), Path(L.__file__), Path(__file__).resolve().parents[1] / "harness" / "maps" / "mapinfo.py")


def _source_digest(town: str) -> str:
    """Digest of what the town's scene is built from: its network, its scenery and ``SCENE_CODE``."""
    from sumodrive.harness.maps.towns import net_file, scenery_file

    h = hashlib.sha256()
    for p in (net_file(town), scenery_file(town), *SCENE_CODE):
        h.update(p.read_bytes() if p.exists() else b"")
    return h.hexdigest()[:16]


@lru_cache(maxsize=4)
def load_scene(town: str, use_disk_cache: bool = True) -> StaticScene:
    """The static scene of ``town``, from the in-process cache, the disk cache, or built."""
    m = load_map(town)
    if not use_disk_cache:
        return build_scene(m)
    path = cache_dir() / f"scene-{town}-g{GEOMETRY_VERSION}-{_source_digest(town)}.npz"
    if path.exists():
        try:
            with np.load(path) as z:
                return StaticScene(town=town, **{k: z[k] for k in _FIELDS})
        except (OSError, ValueError, KeyError) as exc:
            log.warning("ignoring unreadable scene cache %s: %s", path, exc)
    scene = build_scene(m)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp.npz")
        np.savez(tmp, **{k: getattr(scene, k) for k in _FIELDS})
        os.replace(tmp, path)
    except OSError as exc:
        log.warning("could not write the scene cache %s: %s", path, exc)
    return scene

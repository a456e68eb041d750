"""The renderer: a snapshot, the ego pose and a weather -> per-camera RGB / segmentation / depth.

Per frame the actors are placed by one numba kernel (``render.actors.build_actors``). Per camera one
numba pass (``_raster_camera``) skips the static chunks and the actors outside the frustum, moves the
rest into the camera frame and z-buffers them with the rasterizer's loop (``render.raster``), back
faces culled, nearest chunks first, skipping the farther chunks, actors and faces wholly behind the
depth drawn so far (tested by 8 px tiles; the image does not depend on it), into buffers reused
from call to call: per pixel the front face (static face ``f``,
or actor face ``f - n_static``) and its depth. The wanted modalities are read off the buffers: seg =
the face's label (Sky 13 where nothing), depth = z along the optical axis (1000 m where nothing), both
in one numba pass, and RGB = deferred shading (``render.shading``), only when asked for. Nothing here
talks to SUMO.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from sumodrive.harness.core.config import Weather
from sumodrive.harness.core.types import CameraSpec, Pose, Snapshot
from sumodrive.harness.maps.mapinfo import MapInfo, load_map
from sumodrive.render import labels as L
from sumodrive.render.actors import ActorMesh, build_actors, lamp_colors
from sumodrive.render.camera import aabb_in_frustum, frustum_planes, intrinsics, world_to_camera
from sumodrive.render.raster import (
    EMPTY_DEPTH,
    EMPTY_FACE,
    TILE_PX,
    behind_tiles,
    project_vertices,
    raster_faces,
    tile_max,
)
from sumodrive.render.scene import StaticScene, build_scene, load_scene
from sumodrive.render.shading import (
    N_REC,
    SKY_DEPTH_M,
    Lighting,
    add_rain,
    face_records,
    lighting_from_weather,
    set_lamp_records,
    shade,
)

ALL_MODALITIES = frozenset({"rgb", "seg", "depth"})
NEAR_M = 0.1  # [m] near clipping plane
FAR_M = 3000.0  # [m] far plane used for frustum culling only
#: Whether back faces are culled when rasterizing (recorded in scene.npz).
BACKFACE_CULLING = True
#: Once the chunks whose box comes nearer than this are drawn (nearest first), the farther chunks,
#: the actors and their faces are tested against the depth drawn so far, by tiles, and skipped
#: where wholly behind it (0: nothing skipped; the pixels are the same either way).
OCCLUDER_M = 25.0  # [m]
#: ... and again each time the chunks drawn get this many times farther.
OCCLUDER_GROWTH = 2.0
#: Weathers whose static face records a renderer keeps (a few MB each).
_KEPT_WEATHERS = 6


@njit(cache=True)
def _box_visible(box, planes):
    """Whether the world box ``(2, 3)`` (min, max corner) is not wholly outside a frustum plane."""
    for k in range(planes.shape[0]):
        d = planes[k, 3]
        for a in range(3):
            n = planes[k, a]
            d += n * (box[1, a] if n >= 0.0 else box[0, a])
        if d < 0.0:
            return False
    return True


@njit(cache=True)
def _boxes_visible(boxes, planes, out):
    """``out[a] |= `` whether box ``a`` of ``boxes`` (A, 2, 3) is in the frustum (the camera pass's test)."""
    for a in range(boxes.shape[0]):
        if not out[a] and _box_visible(boxes[a], planes):
            out[a] = True


@njit(cache=True)
def _transform(verts, v0, v1, rot, trans, out):
    """``out[:v1 - v0]`` = vertices ``v0 .. v1 - 1`` moved into the camera frame."""
    for i in range(v0, v1):
        x, y, z = verts[i, 0], verts[i, 1], verts[i, 2]
        o = i - v0
        for k in range(3):
            out[o, k] = rot[k, 0] * x + rot[k, 1] * y + rot[k, 2] * z + trans[k]


@njit(cache=True)
def _box_on_screen(box, rot, trans, fx, fy, cx, cy, near):
    """The world box ``(2, 3)`` in the camera: (u_lo, u_hi, v_lo, v_hi, z_min, in_front), the screen
    rectangle of its corners (pixels) and its nearest depth; ``in_front`` False (and the rectangle
    meaningless) where a corner is nearer than ``near``."""
    u_lo, u_hi, v_lo, v_hi, z_min = np.inf, -np.inf, np.inf, -np.inf, np.inf
    for k in range(8):
        wx, wy, wz = box[k & 1, 0], box[(k >> 1) & 1, 1], box[k >> 2, 2]
        x = rot[0, 0] * wx + rot[0, 1] * wy + rot[0, 2] * wz + trans[0]
        y = rot[1, 0] * wx + rot[1, 1] * wy + rot[1, 2] * wz + trans[1]
        z = rot[2, 0] * wx + rot[2, 1] * wy + rot[2, 2] * wz + trans[2]
        z_min = min(z_min, z)
        if z >= near:
            u, v = fx * x / z + cx, fy * y / z + cy
            u_lo, u_hi, v_lo, v_hi = min(u_lo, u), max(u_hi, u), min(v_lo, v), max(v_hi, v)
    return u_lo, u_hi, v_lo, v_hi, z_min, z_min >= near


@njit(cache=True)
def _raster_chunk(c, chunk_aabb, vstart, fstart, verts, faces, rot, trans, fx, fy, cx, cy, near, cull, depth, fidx,
                  vbuf, su, sv, siz, table):  # fmt: skip
    n = vstart[c + 1] - vstart[c]
    _transform(verts, vstart[c], vstart[c + 1], rot, trans, vbuf)
    vc = vbuf[:n]
    project_vertices(vc, fx, fy, cx, cy, near, su, sv, siz)
    raster_faces(vc, faces[fstart[c] : fstart[c + 1]], su, sv, siz, fx, fy, cx, cy, near, cull, fstart[c],
                 depth, fidx, table)  # fmt: skip


@njit(cache=True)
def _raster_camera(chunk_aabb, vstart, fstart, verts, faces, a_verts, a_faces, a_face_start, a_aabb, rot, trans,
                   planes, fx, fy, cx, cy, near, cull, use_chunks, depth, fidx, vbuf, su, sv, siz,
                   occluder_m, tiles):  # fmt: skip
    """Z-buffer one camera: the static chunks inside the frustum (face id = static face), then the
    actors inside it (face id = number of static faces + actor face).

    The rasterizer's depth test makes the image independent of the drawing order, so the chunks are
    drawn nearest first; with ``occluder_m`` > 0, once those nearer than that are drawn, the depth
    buffer's ``tile_max`` table (``tiles``) is taken, and the farther chunks, the actors and their
    faces wholly behind it are skipped: what they would draw is covered by something nearer, so the
    image is the same, pixel for pixel, as drawing everything. Returns the number of chunks and
    actors skipped so."""
    depth[:, :] = EMPTY_DEPTH
    fidx[:, :] = EMPTY_FACE
    height, width = depth.shape
    n_c = chunk_aabb.shape[0]
    table = tiles[:0, :0]  # none yet: nothing skipped
    boxes = np.empty((n_c, 5))
    order = np.empty(n_c, np.int64)
    n_vis = 0
    for c in range(n_c):
        if use_chunks and not _box_visible(chunk_aabb[c], planes):
            continue
        u_lo, u_hi, v_lo, v_hi, z_min, in_front = _box_on_screen(chunk_aabb[c], rot, trans, fx, fy, cx, cy, near)
        boxes[c, 0], boxes[c, 1], boxes[c, 2], boxes[c, 3] = u_lo, u_hi, v_lo, v_hi
        boxes[c, 4] = z_min if in_front else -np.inf
        order[n_vis] = c
        n_vis += 1
    order = order[:n_vis]
    order = order[np.argsort(boxes[order, 4], kind="mergesort")]
    skipped = 0
    level = occluder_m
    for k in range(n_vis):
        c = order[k]
        z_min = boxes[c, 4]
        if occluder_m > 0.0 and z_min >= level:
            tile_max(depth, tiles)
            table = tiles
            while level <= z_min:
                level *= OCCLUDER_GROWTH
        if table.shape[0] > 0 and behind_tiles(boxes[c, 0], boxes[c, 1], boxes[c, 2], boxes[c, 3], z_min, table,
                                               width, height):  # fmt: skip
            skipped += 1
            continue
        _raster_chunk(c, chunk_aabb, vstart, fstart, verts, faces, rot, trans, fx, fy, cx, cy, near, cull, depth,
                      fidx, vbuf, su, sv, siz, table)  # fmt: skip
    if occluder_m > 0.0:
        tile_max(depth, tiles)
        table = tiles
    n_static = faces.shape[0]
    first = True
    for a in range(a_aabb.shape[0]):
        if not _box_visible(a_aabb[a], planes):
            continue
        if table.shape[0] > 0:
            u_lo, u_hi, v_lo, v_hi, z_min, in_front = _box_on_screen(a_aabb[a], rot, trans, fx, fy, cx, cy, near)
            if in_front and behind_tiles(u_lo, u_hi, v_lo, v_hi, z_min, table, width, height):
                skipped += 1
                continue
        if first:  # the actors' vertices are moved and projected once, when one is visible
            first = False
            _transform(a_verts, 0, a_verts.shape[0], rot, trans, vbuf)
            project_vertices(vbuf[: a_verts.shape[0]], fx, fy, cx, cy, near, su, sv, siz)
        f0, f1 = a_face_start[a], a_face_start[a + 1]
        raster_faces(vbuf[: a_verts.shape[0]], a_faces[f0:f1], su, sv, siz, fx, fy, cx, cy, near, cull,
                     n_static + f0, depth, fidx, table)  # fmt: skip
    return skipped


@njit(cache=True)
def seg_depth(fidx, depth, s_label, a_label, want_seg, want_depth, seg, depth_m):
    """seg (label of the face, Sky where none) and depth_m (z, SKY_DEPTH_M where none) of the buffers."""
    n_static = s_label.shape[0]
    sky_depth = np.float32(SKY_DEPTH_M)
    for y in range(fidx.shape[0]):
        for x in range(fidx.shape[1]):
            f = fidx[y, x]
            if want_seg:
                seg[y, x] = L.SKY if f < 0 else (s_label[f] if f < n_static else a_label[f - n_static])
            if want_depth:
                depth_m[y, x] = sky_depth if f < 0 else depth[y, x]


@dataclass(frozen=True)
class CameraView:
    """One camera's share of a frame: world_to_camera (4, 4), K (3, 3), chunks (k,) int64 visible
    static chunks, actor_faces (m,) int64 indices of the visible actor faces."""

    spec: CameraSpec
    world_to_camera: np.ndarray
    K: np.ndarray
    chunks: np.ndarray
    actor_faces: np.ndarray


@dataclass(frozen=True)
class FrameGeometry:
    """What a frame hands the rasterizer: the frame's actors, lamp colours and per-camera views."""

    actors: ActorMesh
    lamp_rgb: np.ndarray
    views: tuple[CameraView, ...]


class Renderer:
    """Renders a town's frames. ``Renderer(mapinfo)``; the static scene is built once (cached).

    Args:
        mapinfo: the town's ``MapInfo``.
        use_chunks: skip static chunks outside each frustum (``False`` draws every chunk; the
            pixels are the same, only slower).
        occluder_m: skip what the near chunks hide, tested once those nearer than this are drawn
            (``OCCLUDER_M``; 0: draw everything in the frustum; the pixels are the same).
    """

    def __init__(self, mapinfo: MapInfo, use_chunks: bool = True, scene: StaticScene | None = None,
                 occluder_m: float = OCCLUDER_M):  # fmt: skip
        self.map = mapinfo
        self.occluder_m = float(occluder_m)
        self.last_skipped = 0  # chunks and actors the last rasterize_view skipped as hidden
        if scene is None:
            scene = load_scene(mapinfo.town) if mapinfo is load_map(mapinfo.town) else build_scene(mapinfo)
        self.scene = scene
        self.use_chunks = bool(use_chunks)
        self._all_chunks = np.arange(scene.n_chunks, dtype=np.int64)
        self._max_chunk_verts = int(np.diff(scene.chunk_vert_start).max()) if scene.n_chunks else 0
        self._verts_buf = np.empty((0, 3))
        self._screen_buf = np.empty((3, 0))
        self._zbuf: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]] = {}
        self._no_seg = np.empty((1, 1), np.uint8)
        self._no_depth = np.empty((1, 1), np.float32)
        self._records: dict[Weather, np.ndarray] = {}
        self._lamp_faces = np.flatnonzero(scene.lamp >= 0)

    # ------------------------------------------------------------------ geometry of a frame
    def frame_geometry(
        self,
        snapshot: Snapshot,
        ego_pose: Pose,
        cameras: tuple[CameraSpec, ...],
        exclude_vehicle: str | None = None,
    ) -> FrameGeometry:
        """Actors of ``snapshot`` and, per camera, the static chunks and actor faces it draws."""
        actors = build_actors(snapshot, exclude_vehicle=exclude_vehicle)
        lamp_rgb = lamp_colors(self.scene, snapshot)
        views = []
        for spec in cameras:
            w2c = world_to_camera(ego_pose, spec)
            K = intrinsics(spec)
            if self.use_chunks:
                vis = aabb_in_frustum(self.scene.chunk_aabb, w2c, K, spec.width_px, spec.height_px, NEAR_M, FAR_M)
                chunks = np.flatnonzero(vis).astype(np.int64)
            else:
                chunks = self._all_chunks
            if actors.n_faces:
                avis = aabb_in_frustum(actors.aabb, w2c, K, spec.width_px, spec.height_px, NEAR_M, FAR_M)
                afaces = np.flatnonzero(avis[actors.actor]).astype(np.int64)
            else:
                afaces = np.zeros(0, np.int64)
            views.append(CameraView(spec, w2c, K, chunks, afaces))
        return FrameGeometry(actors, lamp_rgb, tuple(views))

    def scene_triangles(
        self,
        snapshot: Snapshot,
        ego_pose: Pose,
        cameras: tuple[CameraSpec, ...],
        exclude_vehicle: str | None = None,
        geometry: FrameGeometry | None = None,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The union over ``cameras`` of the triangles handed to the rasterizer, in the world frame.

        Returns vertices (V, 3) float64, faces (F, 3) int64, labels (F,) uint8."""
        g = geometry or self.frame_geometry(snapshot, ego_pose, cameras, exclude_vehicle)
        sc = self.scene
        chunks = np.unique(np.concatenate([v.chunks for v in g.views])) if g.views else np.zeros(0, np.int64)
        gfaces = sc.global_faces()
        sel = np.concatenate([np.arange(sc.chunk_face_start[c], sc.chunk_face_start[c + 1]) for c in chunks]) \
            if len(chunks) else np.zeros(0, np.int64)  # fmt: skip
        a_sel = np.unique(np.concatenate([v.actor_faces for v in g.views])) if g.views else np.zeros(0, np.int64)
        verts = np.vstack([sc.vertices, g.actors.vertices])
        faces = np.vstack([gfaces[sel], g.actors.faces[a_sel] + len(sc.vertices)])
        labels = np.concatenate([sc.label[sel], g.actors.label[a_sel]])
        used, inv = np.unique(faces.ravel(), return_inverse=True)
        return verts[used].astype(np.float64), inv.reshape(-1, 3).astype(np.int64), labels.astype(np.uint8)

    # ------------------------------------------------------------------ rendering
    def face_records(self, lighting: Lighting, actors: ActorMesh, lamp_rgb: np.ndarray,
                     actors_seen: np.ndarray | None = None) -> np.ndarray:  # fmt: skip
        """(n_static + actor faces, N_REC) uint32 face records of a frame under ``lighting``: the
        static faces' (built once per weather and kept), this frame's lamp colours and actors (with
        ``actors_seen`` (A,) bool, only those actors': the others' rows are left as they were, for
        no pixel shows them)."""
        n_static = self.scene.n_faces
        need = n_static + actors.n_faces
        buf = self._records.get(lighting.weather)
        if buf is None or buf.shape[0] < need:
            if buf is None:
                if len(self._records) >= _KEPT_WEATHERS:
                    self._records.pop(next(iter(self._records)))
                sc = self.scene
                static = face_records(sc.color, sc.material, sc.normal, lighting)
            else:
                static = buf[:n_static]
            grown = np.empty((n_static + max(2 * (need - n_static), 4096), N_REC), np.uint32)
            grown[:n_static] = static
            buf = self._records[lighting.weather] = grown
        if actors_seen is None:
            face_records(actors.color, actors.material, actors.normal, lighting, out=buf[n_static:need])
        else:
            faces = np.flatnonzero(actors_seen[actors.actor])
            if len(faces):
                recs = face_records(actors.color[faces], actors.material[faces], actors.normal[faces], lighting)
                buf[n_static + faces] = recs
        set_lamp_records(buf, self._lamp_faces, self.scene.lamp, lamp_rgb)
        return buf[:need]

    def _scratch(self, n_verts: int, width_px: int, height_px: int):
        """Reused buffers: vertices (n, 3) and their screen coordinates, depth / face (H, W)."""
        if self._verts_buf.shape[0] < n_verts:
            n = max(n_verts, 2 * self._verts_buf.shape[0])
            self._verts_buf = np.empty((n, 3))
            self._screen_buf = np.empty((3, n))
        key = (height_px, width_px)
        if key not in self._zbuf:
            tiles = (-(-height_px // TILE_PX), -(-width_px // TILE_PX))
            self._zbuf[key] = (np.empty(key, np.float32), np.empty(key, np.int32), np.empty(tiles, np.float32))
        return self._verts_buf, self._screen_buf, *self._zbuf[key]

    def rasterize_view(self, actors: ActorMesh, spec: CameraSpec, w2c: np.ndarray, K: np.ndarray,
                       planes: np.ndarray | None = None):  # fmt: skip
        """Z-buffer one camera: (depth (H, W) float32, face (H, W) int32), where face f < n_static is
        static face f and f >= n_static actor face f - n_static (-1: nothing). The buffers are reused
        by the next call with the same image size. ``planes``: the camera's ``frustum_planes`` where
        the caller has them already."""
        sc = self.scene
        vbuf, scr, depth, fidx, tiles = self._scratch(
            max(self._max_chunk_verts, actors.vertices.shape[0]), spec.width_px, spec.height_px
        )
        if planes is None:
            planes = frustum_planes(w2c, K, spec.width_px, spec.height_px, NEAR_M, FAR_M)
        self.last_skipped = _raster_camera(
            sc.chunk_aabb, sc.chunk_vert_start, sc.chunk_face_start, sc.vertices, sc.faces,
            actors.vertices, actors.faces32, actors.face_start, actors.aabb,
            np.ascontiguousarray(w2c[:3, :3]), np.ascontiguousarray(w2c[:3, 3]), planes,
            K[0, 0], K[1, 1], K[0, 2], K[1, 2], NEAR_M, BACKFACE_CULLING, self.use_chunks, depth, fidx,
            vbuf, scr[0], scr[1], scr[2], self.occluder_m, tiles,
        )  # fmt: skip
        return depth, fidx

    def render(
        self,
        snapshot: Snapshot,
        ego_pose: Pose,
        weather: Weather,
        cameras: tuple[CameraSpec, ...],
        modalities: frozenset[str] = ALL_MODALITIES,
        seed: int = 0,
        step: int = 0,
        exclude_vehicle: str | None = None,
    ) -> dict[str, dict[str, np.ndarray]]:
        """Render ``cameras`` for one frame.

        Returns ``{camera name: {modality: array}}``: "rgb" (H, W, 3) uint8, "seg" (H, W) uint8 CARLA
        label ids (Sky 13 where nothing is hit), "depth" (H, W) float32 metres along the optical
        axis (1000 m where nothing is hit). Only the modalities asked for are computed. Rain streaks
        are seeded by (seed, step, camera index)."""
        unknown = set(modalities) - ALL_MODALITIES
        if unknown:
            raise ValueError(f"unknown modalities {sorted(unknown)}; valid: {sorted(ALL_MODALITIES)}")
        want_rgb, want_seg, want_depth = "rgb" in modalities, "seg" in modalities, "depth" in modalities
        a = build_actors(snapshot, exclude_vehicle=exclude_vehicle)
        sc = self.scene
        views = []
        for spec in cameras:
            w2c, K = world_to_camera(ego_pose, spec), intrinsics(spec)
            views.append((w2c, K, frustum_planes(w2c, K, spec.width_px, spec.height_px, NEAR_M, FAR_M)))
        if want_rgb:
            lighting = lighting_from_weather(weather)
            seen = np.zeros(a.aabb.shape[0], bool)  # records only for the actors some camera can draw
            for _w2c, _K, planes in views:
                _boxes_visible(a.aabb, planes, seen)
            records = self.face_records(lighting, a, lamp_colors(sc, snapshot), seen)
        out: dict[str, dict[str, np.ndarray]] = {}
        for ci, (spec, (w2c, K, planes)) in enumerate(zip(cameras, views, strict=True)):
            depth, fidx = self.rasterize_view(a, spec, w2c, K, planes)
            frames: dict[str, np.ndarray] = {}
            if want_seg or want_depth:
                seg = np.empty(fidx.shape, np.uint8) if want_seg else self._no_seg
                dm = np.empty(fidx.shape, np.float32) if want_depth else self._no_depth
                seg_depth(fidx, depth, sc.label, a.label, want_seg, want_depth, seg, dm)
                if want_seg:
                    frames["seg"] = seg
                if want_depth:
                    frames["depth"] = dm
            if want_rgb:
                c2w = np.linalg.inv(w2c)
                rgb = shade(fidx, depth, records, c2w, K, lighting)
                add_rain(rgb, lighting.rain_intensity, seed, step, ci)
                frames["rgb"] = rgb
            out[spec.name] = frames
        return out


_RENDERERS: dict[str, Renderer] = {}


def renderer_for(town: str) -> Renderer:
    """The renderer of ``town``, built once per process (its static scene is the expensive part)."""
    if town not in _RENDERERS:
        _RENDERERS[town] = Renderer(load_map(town))
    return _RENDERERS[town]

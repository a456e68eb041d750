"""The renderer: a snapshot, the ego pose and a weather -> per-camera RGB / segmentation / depth.

Per camera: the static scene's chunks inside the frustum are gathered and moved to the camera frame
(one numba pass), the frame's actors inside the frustum are added, both are z-buffered by
``render.raster.rasterize`` (face index + depth per pixel), and the wanted modalities are read off
the buffers: seg = the face's label (Sky 13 where nothing), depth = z along the optical axis
(1000 m where nothing), RGB = deferred shading (``render.shading``). Nothing here talks to SUMO.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from harness.config import Weather
from harness.mapinfo import MapInfo, load_map
from harness.types import CameraSpec, Pose, Snapshot
from render import labels as L
from render.actors import ActorMesh, build_actors, lamp_colors
from render.camera import aabb_in_frustum, intrinsics, world_to_camera
from render.raster import rasterize
from render.scene import StaticScene, build_scene, load_scene
from render.shading import SKY_DEPTH_M, add_rain, lighting_from_weather, shade

ALL_MODALITIES = frozenset({"rgb", "seg", "depth"})
NEAR_M = 0.1  # [m] near clipping plane
FAR_M = 3000.0  # [m] far plane used for frustum culling only
#: Whether back faces are culled when rasterizing (recorded in scene.npz).
BACKFACE_CULLING = True


@njit(cache=True)
def _gather_chunks(chunks, vstart, fstart, verts, faces, rot, trans, out_v, out_f, out_map):
    """Copy the chunks' vertices into the camera frame and their faces with re-based indices."""
    nv = 0
    nf = 0
    for ci in range(chunks.shape[0]):
        c = chunks[ci]
        v0, v1 = vstart[c], vstart[c + 1]
        for i in range(v0, v1):
            x, y, z = verts[i, 0], verts[i, 1], verts[i, 2]
            o = nv + i - v0
            for k in range(3):
                out_v[o, k] = rot[k, 0] * x + rot[k, 1] * y + rot[k, 2] * z + trans[k]
        for j in range(fstart[c], fstart[c + 1]):
            out_f[nf, 0] = faces[j, 0] + nv
            out_f[nf, 1] = faces[j, 1] + nv
            out_f[nf, 2] = faces[j, 2] + nv
            out_map[nf] = j
            nf += 1
        nv += v1 - v0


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
    """

    def __init__(self, mapinfo: MapInfo, use_chunks: bool = True, scene: StaticScene | None = None):
        self.map = mapinfo
        if scene is None:
            scene = load_scene(mapinfo.town) if mapinfo is load_map(mapinfo.town) else build_scene(mapinfo)
        self.scene = scene
        self.use_chunks = bool(use_chunks)
        self._all_chunks = np.arange(scene.n_chunks, dtype=np.int64)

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
    def rasterize_view(self, g: FrameGeometry, view: CameraView):
        """Z-buffer one camera: (depth (H, W) float32, face (H, W) int32, face_map (n,) int64 static
        face of each rasterized static face, n_static)."""
        sc = self.scene
        spec = view.spec
        cs = view.chunks
        nv = int(np.sum(sc.chunk_vert_start[cs + 1] - sc.chunk_vert_start[cs]))
        nf = int(np.sum(sc.chunk_face_start[cs + 1] - sc.chunk_face_start[cs]))
        vcam = np.empty((nv, 3))
        fcam = np.empty((nf, 3), np.int32)
        fmap = np.empty(nf, np.int64)
        rot = np.ascontiguousarray(view.world_to_camera[:3, :3])
        trans = np.ascontiguousarray(view.world_to_camera[:3, 3])
        _gather_chunks(cs, sc.chunk_vert_start, sc.chunk_face_start, sc.vertices, sc.faces, rot, trans,
                       vcam, fcam, fmap)  # fmt: skip
        depth, fidx = rasterize(vcam, fcam, view.K, spec.width_px, spec.height_px, NEAR_M, BACKFACE_CULLING)
        a = g.actors
        if len(view.actor_faces):
            av = a.vertices @ rot.T + trans
            rasterize(av, a.faces[view.actor_faces].astype(np.int32), view.K, spec.width_px, spec.height_px,
                      NEAR_M, BACKFACE_CULLING, depth, fidx, face_offset=nf)  # fmt: skip
        return depth, fidx, fmap, nf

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
        g = self.frame_geometry(snapshot, ego_pose, cameras, exclude_vehicle)
        lighting = lighting_from_weather(weather) if "rgb" in modalities else None
        out: dict[str, dict[str, np.ndarray]] = {}
        sc = self.scene
        for ci, view in enumerate(g.views):
            depth, fidx, fmap, ns = self.rasterize_view(g, view)
            frames: dict[str, np.ndarray] = {}
            hit = fidx >= 0
            if "seg" in modalities:
                table = np.concatenate([sc.label[fmap], g.actors.label[view.actor_faces], [L.SKY]])
                frames["seg"] = table[np.where(hit, fidx, len(table) - 1)].astype(np.uint8)
            if "depth" in modalities:
                frames["depth"] = np.where(hit, depth, np.float32(SKY_DEPTH_M)).astype(np.float32)
            if "rgb" in modalities:
                a = g.actors
                af = view.actor_faces
                c2w = np.linalg.inv(view.world_to_camera)
                rgb = shade(fidx, depth, fmap, ns, (sc.color, sc.material, sc.normal),
                            (a.color[af], a.material[af], a.normal[af]), sc.lamp, g.lamp_rgb, c2w, view.K,
                            lighting)  # fmt: skip
                add_rain(rgb, lighting.rain_intensity, seed, step, ci)
                frames["rgb"] = rgb
            out[view.spec.name] = frames
        return out

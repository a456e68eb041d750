"""Renderer benchmark: ms per three-camera frame (RGB + seg + depth, 300 x 300) on town01, busy,
against two anchors that draw the same triangles from the same poses, all timed in one run.

Real SUMO snapshots; the ego moves along a planned route (several poses, one snapshot each). Every
repeat walks the frames and, per frame, times each of the contenders below in a rotating order
(interleaved, so a noisy neighbour on a shared core hits them alike). Each is first warmed up.

* **ours**: ``Renderer.render`` of the three 300 px cameras with RGB + seg + depth (the headline,
  ``value``), and with seg + depth only; whole render calls at 96 px and 192 px beside them. Also
  the same render with ``occluder_m=0`` (``no_skip_ms``: nothing skipped as hidden behind the near
  chunks, the camera pass before that change), its pixels checked identical (``no_skip_same``).
* **llvmpipe** (Mesa's software OpenGL through moderngl, headless EGL, ``LP_NUM_THREADS=1`` set
  before the context is made): the static scene is uploaded once, outside the timing, as one vertex
  buffer (float32, relative to the scene's centre) and one index buffer holding the chunks one
  after the other, plus a texture of per-face labels. Per frame, inside the timing: the actors are
  built (``build_actors``, the same call ours makes) and their vertices, faces and labels uploaded;
  per camera the static chunks and the actors whose AABB is in the frustum (the test ours uses) are
  drawn, consecutive ones merged into one draw call, with the same pinhole intrinsics (pixel centres
  at +0.5), near plane (``NEAR_M``), depth test (``GL_LESS``) and back-face culling (our
  counter-clockwise-in-the-image front faces are clockwise in GL's window frame, which is not
  flipped here, so ``front_face = "cw"``). The fragment shader writes the camera-space z to a
  float32 colour attachment and the face's label (``gl_PrimitiveID`` plus the draw's first face,
  looked up in the label texture) to an 8-bit one, cleared to 1000 m / Sky like ours; both are read
  back to numpy inside the timing. ``llvmpipe_gl_ms`` is the same without ``build_actors``.
* **embree** (through trimesh, ``RayMeshIntersector.intersects_first``, embreex): per frame the
  BVH of the frame's triangles (``Renderer.scene_triangles``: the union of what the three cameras
  hand the rasterizer) is built outside the timing and its build time reported apart
  (``embree_build_ms``: Trimesh + embree scene + commit, plus the face planes). Timed: one
  first-hit query through every pixel centre of the three cameras, and depth (z along the optical
  axis, from the hit face's plane) and labels derived from the hit faces. Embree does not cull back
  faces and has no near plane, so where those matter it sees something other than ours.

For each anchor the agreement with our depth and labels is printed: the fraction of pixels whose
label matches and whose depth is within max(1 cm, 0.1 %) of ours (``agree_*``), and the fraction
whose label matches (``label_agree_*``), pooled over the frames. Everything runs on one thread
(OMP / MKL / OpenBLAS / numba one thread, as the runner's workers; ``--lp-threads`` sets
``LP_NUM_THREADS``); CPU time / wall time per contender (``cpu_over_wall``, all the process's
threads) tells whether it did. Also a breakdown of ours (actors + lamps, culling + transform +
rasterization, seg/depth, shading + rain; the frame's face records count with the actors).

    python benchmarks/render_bench.py [--frames N] [--repeats R]

from the repository root after ``pip install -e ".[test,bench]"`` (the test extra brings embreex,
the bench extra moderngl). Without moderngl or a working EGL one line says so, and the baseline is
embree.

Last line: {"metric": "render_ms_per_3cam_frame", "value", "unit": "ms", "baseline" (llvmpipe,
else embree), "ratio" (baseline / ours, > 1: ours is faster), "ratio_seg_depth" (baseline / ours
seg + depth only: the like-for-like one, the anchors do no shading), "ratio_embree", "ratio_paired"
(medians of the per-iteration ratios), "embree_ms",
"embree_build_ms", "llvmpipe_ms", "seg_depth_ms", "ms_96px_*", agreements, "triangles_per_frame", ...}.
"""

from __future__ import annotations

import os

# One thread for every numeric library, as the runner's workers (harness.core.threads.THREAD_ENV): OpenBLAS
# threads left spinning after a matrix product would otherwise take the second core from whatever runs next.
for _k in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ[_k] = "1"

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from sumodrive.harness.core.config import get_weather  # noqa: E402
from sumodrive.harness.core.types import CameraSpec, Pose, default_rig  # noqa: E402
from sumodrive.harness.runs.render_tool import choose_ego_pose  # noqa: E402
from sumodrive.harness.sim.world import World  # noqa: E402
from sumodrive.render import labels as L  # noqa: E402
from sumodrive.render.camera import aabb_in_frustum, intrinsics, world_to_camera  # noqa: E402
from sumodrive.render.renderer import BACKFACE_CULLING, FAR_M, NEAR_M  # noqa: E402
from sumodrive.render.shading import SKY_DEPTH_M  # noqa: E402

DEPTH_TOL_M, DEPTH_TOL_REL = 0.01, 1e-3


def _agreement(seg_a, depth_a, seg_o, depth_o) -> tuple[int, int, int]:
    """(pixels whose label and depth agree, pixels whose label agrees, pixels)."""
    lab = seg_a == seg_o
    dep = np.abs(depth_a.astype(np.float64) - depth_o) <= np.maximum(DEPTH_TOL_M, DEPTH_TOL_REL * depth_o)
    return int((lab & dep).sum()), int(lab.sum()), int(lab.size)


def _runs(idx: np.ndarray, start: np.ndarray) -> list[tuple[int, int]]:
    """Face ranges [f0, f1) of the sorted items ``idx`` (item i owns ``start[i]:start[i + 1]``),
    consecutive items merged."""
    if len(idx) == 0:
        return []
    cut = np.flatnonzero(np.diff(idx) != 1) + 1
    return [(int(start[g[0]]), int(start[g[-1] + 1])) for g in np.split(idx, cut)]


# ------------------------------------------------------------------ embree anchor
class EmbreeFrame:
    """The BVH of one frame's triangles and their planes and labels, built at construction (``build_ms``)."""

    def __init__(self, verts, faces, labels):
        import trimesh
        from trimesh.ray.ray_pyembree import RayMeshIntersector

        t0, c0 = time.perf_counter(), time.process_time()
        mesh = trimesh.Trimesh(verts, faces, process=False)
        self.inter = RayMeshIntersector(mesh)
        self.inter.intersects_first(verts[:1] + [0.0, 0.0, 10.0], np.array([[0.0, 0.0, -1.0]]))  # commit the BVH
        tri = verts[faces]
        self.p0 = tri[:, 0]
        self.normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        self.build_ms = (time.perf_counter() - t0) * 1e3
        self.build_cpu_ms = (time.process_time() - c0) * 1e3
        self.labels = labels
        self.n_faces = len(faces)


class EmbreeRays:
    """Pixel-centre rays of a rig in the camera frames, ``(u - cx) / fx, (v - cy) / fy, 1`` (so that
    the ray parameter of a hit is its z along the optical axis)."""

    def __init__(self, rig):
        self.rig = rig
        self.cam_dirs = []
        for cam in rig:
            K = intrinsics(cam)
            v, u = np.meshgrid(np.arange(cam.height_px) + 0.5, np.arange(cam.width_px) + 0.5, indexing="ij")
            d = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones_like(u)], -1).reshape(-1, 3)
            self.cam_dirs.append(d)

    def render(self, ef: EmbreeFrame, pose) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """{camera: (seg (H, W) uint8, depth (H, W) float32)} by first-hit ray casting."""
        origins, dirs = [], []
        for cam, d in zip(self.rig, self.cam_dirs, strict=True):
            w2c = world_to_camera(pose, cam)
            rot = w2c[:3, :3]
            o = -rot.T @ w2c[:3, 3]
            dirs.append(d @ rot)  # world directions, camera z component 1
            origins.append(np.broadcast_to(o, d.shape))
        origins, dirs = np.concatenate(origins), np.concatenate(dirs)
        tri = ef.inter.intersects_first(origins, dirs)
        hit = tri >= 0
        th = tri[hit]
        n = ef.normal[th]
        # ray o + s d meets the face's plane at s = ((p0 - o) . n) / (d . n); s = z (d has camera z 1)
        s = np.einsum("ij,ij->i", ef.p0[th] - origins[hit], n) / np.einsum("ij,ij->i", dirs[hit], n)
        seg = np.full(len(tri), L.SKY, np.uint8)
        seg[hit] = ef.labels[th]
        depth = np.full(len(tri), SKY_DEPTH_M, np.float32)
        depth[hit] = s
        out, k = {}, 0
        for cam in self.rig:
            m = cam.width_px * cam.height_px
            out[cam.name] = (seg[k : k + m].reshape(cam.height_px, cam.width_px),
                             depth[k : k + m].reshape(cam.height_px, cam.width_px))  # fmt: skip
            k += m
        return out


# ------------------------------------------------------------------ llvmpipe anchor
_VS = """
#version 330
uniform mat3 rot;
uniform vec3 trans;
uniform vec4 intr;   // fx, fy, cx, cy
uniform vec2 size;   // W, H
uniform vec2 clip;   // near, far
in vec3 in_pos;
out float v_z;
void main() {
    vec3 p = rot * in_pos + trans;
    v_z = p.z;
    float n = clip.x, f = clip.y;
    // window x = u = fx x / z + cx, window y = v = fy y / z + cy (rows not flipped)
    gl_Position = vec4((2.0 * intr.x * p.x + (2.0 * intr.z - size.x) * p.z) / size.x,
                       (2.0 * intr.y * p.y + (2.0 * intr.w - size.y) * p.z) / size.y,
                       ((f + n) * p.z - 2.0 * f * n) / (f - n),
                       p.z);
}
"""
_FS = """
#version 330
uniform sampler2D labels;
uniform int base;
uniform int lw;
in float v_z;
layout(location = 0) out float o_depth;
layout(location = 1) out float o_label;
void main() {
    int id = base + gl_PrimitiveID;
    o_depth = v_z;
    o_label = texelFetch(labels, ivec2(id % lw, id / lw), 0).r;
}
"""
_LW = 1024  # label texture width


class GLAnchor:
    """Depth + labels of a frame by Mesa llvmpipe (moderngl, headless EGL)."""

    def __init__(self, scene, lp_threads: int):
        os.environ["LP_NUM_THREADS"] = str(lp_threads)
        mesa_json = "/usr/share/glvnd/egl_vendor.d/50_mesa.json"
        if os.path.exists(mesa_json):
            os.environ.setdefault("__EGL_VENDOR_LIBRARY_FILENAMES", mesa_json)
        import moderngl

        self.mgl = moderngl
        ctx = moderngl.create_standalone_context(backend="egl")
        self.ctx = ctx
        self.renderer = ctx.info["GL_RENDERER"]
        self.version = ctx.info["GL_VERSION"]
        self.prog = ctx.program(vertex_shader=_VS, fragment_shader=_FS)
        self.prog["lw"].value = _LW
        self.prog["clip"].value = (NEAR_M, FAR_M)
        self.scene = scene
        # static scene: once, outside the timing
        self.origin = scene.chunk_aabb.reshape(-1, 3).mean(0) if scene.n_chunks else np.zeros(3)
        self.svbo = ctx.buffer((scene.vertices - self.origin).astype("f4").tobytes())
        self.sibo = ctx.buffer(scene.global_faces().astype("i4").tobytes())
        self.svao = ctx.vertex_array(self.prog, [(self.svbo, "3f", "in_pos")], self.sibo, index_element_size=4)
        self.slab = self._label_texture(scene.label)
        # actors: buffers reused from frame to frame, grown when needed
        self._acap = 0
        self.avbo = self.aibo = self.avao = self.alab = None
        self._fbos = {}
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.depth_func = "<"
        if BACKFACE_CULLING:
            ctx.enable(moderngl.CULL_FACE)
            ctx.front_face = "cw"
            ctx.cull_face = "back"

    def _label_texture(self, labels, tex=None):
        rows = max(1, -(-len(labels) // _LW))
        data = np.zeros(rows * _LW, np.uint8)
        data[: len(labels)] = labels
        if tex is None or tex.height < rows:
            if tex is not None:
                tex.release()
            tex = self.ctx.texture((_LW, max(rows, 2 * (tex.height if tex else 0))), 1, dtype="f1")
            tex.filter = (self.mgl.NEAREST, self.mgl.NEAREST)
        tex.write(data.tobytes(), viewport=(0, 0, _LW, rows))
        return tex

    def _fbo(self, w, h):
        if (w, h) not in self._fbos:
            ctx = self.ctx
            td, tl, rb = (
                ctx.texture((w, h), 1, dtype="f4"),
                ctx.texture((w, h), 1, dtype="f1"),
                ctx.depth_renderbuffer((w, h)),
            )
            self._fbos[(w, h)] = (ctx.framebuffer([td, tl], rb), ctx.framebuffer([td]), ctx.framebuffer([tl], rb))
        return self._fbos[(w, h)]

    def _upload_actors(self, a):
        v = (a.vertices - self.origin).astype("f4")
        f = a.faces32
        need = max(1, len(v)) * 12, max(1, len(f)) * 12
        if self.avbo is None or self.avbo.size < need[0] or self.aibo.size < need[1]:
            for o in (self.avao, self.avbo, self.aibo):
                if o is not None:
                    o.release()
            self.avbo = self.ctx.buffer(reserve=2 * need[0])
            self.aibo = self.ctx.buffer(reserve=2 * need[1])
            self.avao = self.ctx.vertex_array(self.prog, [(self.avbo, "3f", "in_pos")], self.aibo,
                                              index_element_size=4)  # fmt: skip
        if len(v):
            self.avbo.write(v.tobytes())
            self.aibo.write(np.ascontiguousarray(f, dtype=np.int32).tobytes())
        self.alab = self._label_texture(a.label, self.alab)

    def render_actors(self, a, pose, rig) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """{camera: (seg (H, W) uint8, depth (H, W) float32)} of the actors ``a`` and the static scene."""
        sc, prog, tri = self.scene, self.prog, self.mgl.TRIANGLES
        self._upload_actors(a)
        out = {}
        for cam in rig:
            w, h = cam.width_px, cam.height_px
            fbo, fbo_d, fbo_l = self._fbo(w, h)
            w2c, K = world_to_camera(pose, cam), intrinsics(cam)
            vis = np.flatnonzero(aabb_in_frustum(sc.chunk_aabb, w2c, K, w, h, NEAR_M, FAR_M))
            avis = np.flatnonzero(aabb_in_frustum(a.aabb, w2c, K, w, h, NEAR_M, FAR_M)) if a.n_faces else vis[:0]
            rot = w2c[:3, :3]
            prog["rot"].write(np.ascontiguousarray(rot.T, dtype="f4").tobytes())  # column-major
            prog["trans"].value = tuple(w2c[:3, 3] + rot @ self.origin)
            prog["intr"].value = (K[0, 0], K[1, 1], K[0, 2], K[1, 2])
            prog["size"].value = (w, h)
            fbo_d.clear(SKY_DEPTH_M, 0.0, 0.0, 0.0)
            fbo_l.clear(L.SKY / 255.0, 0.0, 0.0, 0.0, depth=1.0)
            fbo.use()
            self.slab.use(0)
            prog["labels"].value = 0
            for f0, f1 in _runs(vis, sc.chunk_face_start):
                prog["base"].value = f0
                self.svao.render(tri, vertices=3 * (f1 - f0), first=3 * f0)
            if len(avis):
                self.alab.use(1)
                prog["labels"].value = 1
                for f0, f1 in _runs(avis, a.face_start):
                    prog["base"].value = f0
                    self.avao.render(tri, vertices=3 * (f1 - f0), first=3 * f0)
            depth, seg = np.empty((h, w), np.float32), np.empty((h, w), np.uint8)
            fbo.read_into(depth, components=1, attachment=0, dtype="f4")
            fbo.read_into(seg, components=1, attachment=1, dtype="f1")
            out[cam.name] = (seg, depth)
        return out


# ------------------------------------------------------------------ the run
def _collect_frames(n_frames: int):
    from sumodrive.harness.maps.mapinfo import plan_route

    frames = []
    with World("town01", "busy", seed=0) as w:
        snap = w.step()
        for _ in range(40):
            snap = w.step()
        m = w.map
        start, _ = choose_ego_pose(m, snap, 0)
        lane = m.nearest_lane((start.x_m, start.y_m))[0]
        goal = max(m.drivable_lanes(), key=lambda ln: np.hypot(*(ln.shape[0] - lane.shape[0])))
        route = plan_route("town01", lane.id, 0.0, goal.id, goal.length_m / 2)
        idx = np.linspace(0, len(route.xy) - 1, n_frames).astype(int)
        for i in idx:
            snap = w.step()
            frames.append((snap, Pose(float(route.xy[i, 0]), float(route.xy[i, 1]), float(route.heading[i]))))
    return m, frames


def _med(v) -> float:
    return round(float(np.median(v)), 3) if len(v) else float("nan")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=12)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--lp-threads", type=int, default=1, help="LP_NUM_THREADS for llvmpipe (0: no rasterizer thread)")
    args = ap.parse_args()

    from sumodrive.render.actors import build_actors, lamp_colors
    from sumodrive.render.renderer import Renderer, seg_depth
    from sumodrive.render.shading import add_rain, lighting_from_weather, shade

    rig = default_rig()
    weather = get_weather("ClearNoon")
    m, frames = _collect_frames(args.frames)
    r = Renderer(m)
    r_all = Renderer(m, occluder_m=0.0, scene=r.scene)  # the same, drawing all it does not skip as hidden
    sc = r.scene
    sd_mods = frozenset({"seg", "depth"})
    rigs = {
        s: tuple(CameraSpec(c.name, s, s, c.fov_deg, c.yaw_deg, c.x_m, c.y_m, c.z_m) for c in rig) for s in (96, 192)
    }

    # anchors, set up outside the timing
    gl, gl_note = None, ""
    try:
        gl = GLAnchor(sc, args.lp_threads)
        if "llvmpipe" not in gl.renderer:
            gl_note = f" (not llvmpipe: GL_RENDERER {gl.renderer!r})"
    except Exception as e:  # noqa: BLE001 - any failure to get a context means no llvmpipe anchor
        print(f"llvmpipe anchor skipped: no moderngl / EGL context ({type(e).__name__}: {e})")
    rays = EmbreeRays(rig)
    ebf, tri_counts = [], []
    for snap, pose in frames:
        verts, faces, labels = r.scene_triangles(snap, pose, rig)
        tri_counts.append(len(faces))
        ebf.append(EmbreeFrame(verts, faces, labels))

    # warm-up (compile, JIT of the shader variants)
    snap0, pose0 = frames[0]
    r.render(snap0, pose0, weather, rig)
    r_all.render(snap0, pose0, weather, rig)
    r.render(snap0, pose0, weather, rig, sd_mods)
    for s in rigs.values():
        r.render(snap0, pose0, weather, s)
        r.render(snap0, pose0, weather, s, sd_mods)
    if gl is not None:
        gl.render_actors(build_actors(snap0), pose0, rig)
    rays.render(ebf[0], pose0)

    def llvmpipe(snap, pose, _):
        t0 = time.perf_counter()
        a = build_actors(snap)
        t1 = time.perf_counter()
        out = gl.render_actors(a, pose, rig)
        times.setdefault("llvmpipe_actors", []).append((t1 - t0) * 1e3)
        times.setdefault("llvmpipe_gl", []).append((time.perf_counter() - t1) * 1e3)
        return out

    jobs = [
        ("ours", lambda snap, pose, _: r.render(snap, pose, weather, rig)),
        ("ours_seg_depth", lambda snap, pose, _: r.render(snap, pose, weather, rig, sd_mods)),
        ("ours_no_skip", lambda snap, pose, _: r_all.render(snap, pose, weather, rig)),
    ]
    for size, srig in rigs.items():
        jobs.append((f"{size}px_all", lambda snap, pose, _, g=srig: r.render(snap, pose, weather, g)))
        jobs.append((f"{size}px_seg_depth", lambda snap, pose, _, g=srig: r.render(snap, pose, weather, g, sd_mods)))
    if gl is not None:
        jobs.append(("llvmpipe", llvmpipe))
    jobs.append(("embree", lambda snap, pose, fi: rays.render(ebf[fi], pose)))

    times: dict[str, list[float]] = {}
    cpu: dict[str, list[float]] = {}
    agree = {"llvmpipe": [0, 0, 0], "embree": [0, 0, 0]}
    same_no_skip = True
    for rep in range(args.repeats):
        for fi, (snap, pose) in enumerate(frames):
            outs = {}
            k = (rep * len(frames) + fi) % len(jobs)  # rotating order
            for name, fn in jobs[k:] + jobs[:k]:
                t0, c0 = time.perf_counter(), time.process_time()
                outs[name] = fn(snap, pose, fi)
                times.setdefault(name, []).append((time.perf_counter() - t0) * 1e3)
                cpu.setdefault(name, []).append((time.process_time() - c0) * 1e3)
            if rep == 0:  # agreement with ours, outside the timing
                for cam in rig:
                    for mod, a in outs["ours"][cam.name].items():
                        same_no_skip &= bool(np.array_equal(a, outs["ours_no_skip"][cam.name][mod]))
                for anchor in agree:
                    if anchor not in outs:
                        continue
                    for cam in rig:
                        o = outs["ours"][cam.name]
                        res = _agreement(*outs[anchor][cam.name], o["seg"], o["depth"])
                        agree[anchor] = [x + y for x, y in zip(agree[anchor], res, strict=True)]

    # breakdown of ours (same work, timed stage by stage)
    light = lighting_from_weather(weather)
    parts = {"actors_ms": [], "raster_ms": [], "seg_depth_ms": [], "shade_ms": []}
    for snap, pose in frames:
        t0 = time.perf_counter()
        a = build_actors(snap)
        records = r.face_records(light, a, lamp_colors(sc, snap))  # once per frame, as render() does
        t1 = time.perf_counter()
        parts["actors_ms"].append((t1 - t0) * 1e3)
        rt = st = sd = 0.0
        for ci, spec in enumerate(rig):
            w2c, K = world_to_camera(pose, spec), intrinsics(spec)
            b = time.perf_counter()
            depth, fidx = r.rasterize_view(a, spec, w2c, K)
            c = time.perf_counter()
            seg, dm = np.empty(fidx.shape, np.uint8), np.empty(fidx.shape, np.float32)
            seg_depth(fidx, depth, sc.label, a.label, True, True, seg, dm)
            d = time.perf_counter()
            rgb = shade(fidx, depth, records, np.linalg.inv(w2c), K, light)
            add_rain(rgb, light.rain_intensity, 0, 0, ci)
            e = time.perf_counter()
            rt, sd, st = rt + c - b, sd + d - c, st + e - d
        parts["raster_ms"].append(rt * 1e3)
        parts["seg_depth_ms"].append(sd * 1e3)
        parts["shade_ms"].append(st * 1e3)
    breakdown = {k: _med(v) for k, v in parts.items()}

    med = {k: _med(v) for k, v in times.items()}
    cpu_wall = {k: round(float(np.sum(cpu[k]) / np.sum(times[k])), 2) for k in cpu}
    value, embree_ms = med["ours"], med["embree"]
    build_ms = _med([e.build_ms for e in ebf])
    build_cpu_wall = round(sum(e.build_cpu_ms for e in ebf) / sum(e.build_ms for e in ebf), 2)
    frac = {
        k: (round(v[0] / v[2], 5) if v[2] else None, round(v[1] / v[2], 5) if v[2] else None) for k, v in agree.items()
    }
    n = len(times["ours"])
    tri = int(np.median(tri_counts))

    print(f"{len(frames)} frames x {args.repeats} repeats, interleaved; medians in ms per 3-camera frame "
          f"(CPU / wall time in brackets)")  # fmt: skip
    print(f"ours, 300 px RGB+seg+depth: {value:.2f} [{cpu_wall['ours']}], seg+depth: {med['ours_seg_depth']:.2f} "
          f"[{cpu_wall['ours_seg_depth']}]; breakdown {breakdown}")  # fmt: skip
    print(f"ours without skipping what the near chunks hide (occluder_m=0, same pixels): {med['ours_no_skip']:.2f} "
          f"-> {med['ours_no_skip'] / value:.2f}x; pixels identical: {same_no_skip}")  # fmt: skip
    print("ours, other sizes: " + ", ".join(f"{k} {med[k]:.2f}" for k in med if k.endswith(("px_all", "px_seg_depth"))))
    if gl is not None:
        print(f"llvmpipe depth+labels, 300 px: {med['llvmpipe']:.2f} [{cpu_wall['llvmpipe']}] "
              f"(build_actors {med['llvmpipe_actors']:.2f} + GL {med['llvmpipe_gl']:.2f}); {gl.renderer}, "
              f"{gl.version}, LP_NUM_THREADS={os.environ.get('LP_NUM_THREADS')}{gl_note}; static scene drawn: "
              f"the chunks in each frustum (merged ranges of one index buffer), actors in each frustum; "
              f"agreement with ours {frac['llvmpipe'][0]} (label {frac['llvmpipe'][1]})")  # fmt: skip
    print(f"embree first hit, prebuilt BVH, 300 px: {embree_ms:.2f} [{cpu_wall['embree']}]; BVH build "
          f"{build_ms:.2f} [{build_cpu_wall}] per frame, outside the timing; agreement with ours "
          f"{frac['embree'][0]} (label {frac['embree'][1]})")  # fmt: skip
    print(f"triangles per frame (union of the 3 cameras' visible chunks and actors): median {tri}; "
          f"static scene {sc.n_faces} in {sc.n_chunks} chunks; agreement = label equal and depth within "
          f"max({DEPTH_TOL_M} m, {DEPTH_TOL_REL:g} x), pooled over {len(frames)} frames x 3 cameras")  # fmt: skip
    baseline = med["llvmpipe"] if gl is not None else embree_ms
    # median of the per-iteration ratios (same frame, timed back to back): steadier on shared cores
    pairs = [("llvmpipe", "ours"), ("llvmpipe", "ours_seg_depth"), ("embree", "ours"), ("embree", "ours_seg_depth")]
    paired = {f"{a}/{b}": _med(np.divide(times[a], times[b])) for a, b in pairs if a in times}
    print(f"paired ratios (median over the {n} iterations of anchor / ours): {paired}")
    result = {
        "metric": "render_ms_per_3cam_frame", "value": value, "unit": "ms",
        "baseline": baseline, "baseline_is": "llvmpipe" if gl is not None else "embree",
        "ratio": round(baseline / value, 2), "ratio_seg_depth": round(baseline / med["ours_seg_depth"], 2),
        "ratio_embree": round(embree_ms / value, 2), "ratio_paired": paired,
        "embree_ms": embree_ms, "embree_build_ms": build_ms,
        "llvmpipe_ms": med.get("llvmpipe"), "llvmpipe_gl_ms": med.get("llvmpipe_gl"),
        "seg_depth_ms": med["ours_seg_depth"], "no_skip_ms": med["ours_no_skip"], "no_skip_same": same_no_skip,
        **{f"ms_{k}": med[k] for k in med if k.endswith(("px_all", "px_seg_depth"))},
        "agree_llvmpipe": frac["llvmpipe"][0], "label_agree_llvmpipe": frac["llvmpipe"][1],
        "agree_embree": frac["embree"][0], "label_agree_embree": frac["embree"][1],
        "cpu_over_wall": cpu_wall, "gl_renderer": gl.renderer if gl is not None else None,
        "lp_num_threads": args.lp_threads, "triangles_per_frame": tri, "samples": n, "breakdown": breakdown,
    }  # fmt: skip
    print(json.dumps(result))


if __name__ == "__main__":
    main()

"""Triangle rasterizer for deferred shading: a z-buffer of depth and front-face index per pixel.

Conventions (shared by the numba kernel and the numpy reference):

* Vertices are in the camera frame (x right, y down, z forward, metres); pixel ``(u, v)`` has its
  centre at ``(u + 0.5, v + 0.5)``; ``depth`` is z along the optical axis, perspective-correct
  (1/z is interpolated linearly in screen space).
* Triangles crossing the near plane ``z = near_m`` are clipped in 3-D (Sutherland-Hodgman, at most
  two output triangles); triangles wholly behind it are skipped.
* Coverage uses the top-left fill rule with edge functions evaluated in float64 in a canonical
  order (each edge from its lexicographically smaller end), so two triangles that share an edge
  compute exactly opposite values on it: no gaps, no pixel covered twice.
* The depth test: a face takes a pixel where it is nearer (``new < old``) or, at an equal depth,
  where its face index is smaller. The image does not depend on the order the faces are drawn in
  (it is the one a strict test gives when the faces are drawn by increasing index), so a caller may
  draw near things first and skip what lies behind them.
* With ``cull_backfaces`` a face is drawn only when it is counter-clockwise as seen from the camera
  (its right-handed normal ``(b - a) x (c - a)`` points towards the lens).

Several meshes go into one z-buffer by passing the buffers of the previous call and a
``face_offset`` that keeps their face indices apart.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

#: Depth buffer value where nothing was drawn.
EMPTY_DEPTH = np.float32(np.inf)
#: Face-index buffer value where nothing was drawn.
EMPTY_FACE = np.int32(-1)
#: Side of the square pixel tiles of an occluder depth table (``tile_max``).
TILE_PX = 8
#: A face is skipped only when its nearest depth is this much (relative) beyond a tile's farthest:
#: far more than the rounding of the interpolated depths (float64, then float32), so skipping never
#: changes a pixel.
OCCLUSION_MARGIN = 1e-4
#: The empty tile table: no face skipped.
NO_TILES = np.zeros((0, 0), np.float32)


class RasterError(ValueError):
    """Bad input to the rasterizer."""


def empty_buffers(width_px: int, height_px: int) -> tuple[np.ndarray, np.ndarray]:
    """Fresh ``depth (H, W) float32`` (inf) and ``face_index (H, W) int32`` (-1) buffers."""
    return (
        np.full((height_px, width_px), EMPTY_DEPTH, dtype=np.float32),
        np.full((height_px, width_px), EMPTY_FACE, dtype=np.int32),
    )


def transform_points(vertices_world: np.ndarray, world_to_camera: np.ndarray) -> np.ndarray:
    """Apply a ``(4, 4)`` rigid transform to ``(V, 3)`` points; returns ``(V, 3)`` float64."""
    v = np.asarray(vertices_world, dtype=np.float64)
    if v.ndim != 2 or v.shape[1] != 3:
        raise RasterError(f"vertices must have shape (V, 3), got {v.shape}")
    m = np.asarray(world_to_camera, dtype=np.float64)
    if m.shape != (4, 4):
        raise RasterError(f"world_to_camera must have shape (4, 4), got {m.shape}")
    return v @ m[:3, :3].T + m[:3, 3]


# ---------------------------------------------------------------------------------------------
# numba kernel
# ---------------------------------------------------------------------------------------------


@njit(cache=True)
def _inside(x, r0, r1, r2, ax0, ax1, ax2, dy0, dy1, dy2, s0, s1, s2, own0, own1, own2):
    """Exact coverage test of pixel column ``x`` in a row (top-left rule)."""
    px = x + 0.5
    e0 = s0 * (r0 - dy0 * (px - ax0))
    if e0 < 0.0 or (e0 == 0.0 and not own0):
        return False
    e1 = s1 * (r1 - dy1 * (px - ax1))
    if e1 < 0.0 or (e1 == 0.0 and not own1):
        return False
    e2 = s2 * (r2 - dy2 * (px - ax2))
    return e2 > 0.0 or (e2 == 0.0 and own2)


@njit(cache=True, error_model="numpy")
def _draw_triangle(u0, v0, iz0, u1, v1, iz1, u2, v2, iz2, face_id, depth, fidx):
    """Scan-convert one screen triangle (pixel coordinates, inverse depths) into the buffers.

    Each edge function is monotone along a row, so a row's covered pixels form one interval: its
    two ends are found with exact edge tests, starting a pixel outside a float estimate of the
    span, and the pixels between them need no test.
    """
    height, width = depth.shape
    area = (u1 - u0) * (v2 - v0) - (v1 - v0) * (u2 - u0)
    if area == 0.0 or not math.isfinite(area):
        return
    if area < 0.0:  # make the orientation positive (E > 0 inside)
        u1, v1, iz1, u2, v2, iz2 = u2, v2, iz2, u1, v1, iz1
        area = -area
    umin = min(u0, min(u1, u2)) - 0.5
    umax = max(u0, max(u1, u2)) - 0.5
    vmin = min(v0, min(v1, v2)) - 0.5
    vmax = max(v0, max(v1, v2)) - 0.5
    if umax < 0.0 or vmax < 0.0 or umin > width - 1 or vmin > height - 1:
        return
    x_lo = int(math.ceil(max(umin, 0.0)))
    x_hi = int(math.floor(min(umax, width - 1.0)))
    y_lo = int(math.ceil(max(vmin, 0.0)))
    y_hi = int(math.floor(min(vmax, height - 1.0)))
    if x_lo > x_hi or y_lo > y_hi:
        return

    # Edge k is opposite vertex k: 0 = (1 -> 2), 1 = (2 -> 0), 2 = (0 -> 1). Canonical form:
    # from the lexicographically smaller end A to B, E_c(p) = dx (py - ay) - dy (px - ax), and the
    # oriented edge function is s * E_c (s = +-1, exact).
    ax0, ay0, dx0, dy0, s0, own0 = _edge(u1, v1, u2, v2)
    ax1, ay1, dx1, dy1, s1, own1 = _edge(u2, v2, u0, v0)
    ax2, ay2, dx2, dy2, s2, own2 = _edge(u0, v0, u1, v1)
    rdy0 = 1.0 / dy0 if dy0 != 0.0 else 0.0
    rdy1 = 1.0 / dy1 if dy1 != 0.0 else 0.0
    rdy2 = 1.0 / dy2 if dy2 != 0.0 else 0.0
    # 1/z is affine in screen space: iz = iz0 + gx (px - u0) + gy (py - v0).
    gx = ((iz1 - iz0) * (v2 - v0) - (v1 - v0) * (iz2 - iz0)) / area
    gy = ((u1 - u0) * (iz2 - iz0) - (iz1 - iz0) * (u2 - u0)) / area

    for y in range(y_lo, y_hi + 1):
        py = y + 0.5
        r0 = dx0 * (py - ay0)
        r1 = dx1 * (py - ay1)
        r2 = dx2 * (py - ay2)
        # Float estimate of the row's span; the exact tests below decide coverage.
        lo, hi, empty = _narrow_span(-np.inf, np.inf, False, dy0, s0, r0, ax0, rdy0)
        lo, hi, empty = _narrow_span(lo, hi, empty, dy1, s1, r1, ax1, rdy1)
        lo, hi, empty = _narrow_span(lo, hi, empty, dy2, s2, r2, ax2, rdy2)
        if empty:
            continue
        lo_f = max(lo - 1.5, x_lo)
        hi_f = min(hi + 0.5, x_hi)
        if not (lo_f <= hi_f):
            continue
        xs = int(math.floor(lo_f))
        xe = int(math.ceil(hi_f))
        while xs <= xe and not _inside(xs, r0, r1, r2, ax0, ax1, ax2, dy0, dy1, dy2, s0, s1, s2, own0, own1, own2):
            xs += 1
        while xe > xs and not _inside(xe, r0, r1, r2, ax0, ax1, ax2, dy0, dy1, dy2, s0, s1, s2, own0, own1, own2):
            xe -= 1
        if xs > xe:
            continue
        iz_row = iz0 + gy * (py - v0) - gx * u0
        drow = depth[y]
        frow = fidx[y]
        # Branch-free so that the loop vectorises: every pixel of the interval takes the division.
        for x in range(xs, xe + 1):
            d = np.float32(1.0 / (iz_row + gx * (x + 0.5)))
            old = drow[x]
            old_f = frow[x]
            take = (d < old) | ((d == old) & (face_id < old_f))
            drow[x] = d if take else old
            frow[x] = face_id if take else old_f


@njit(cache=True, inline="always")
def _narrow_span(lo, hi, empty, dy, s, r, ax, rdy):
    """The row's float span [lo, hi] narrowed by one edge (a row that a horizontal edge leaves
    outside is ``empty``)."""
    if dy == 0.0:
        return lo, hi, empty or s * r < 0.0
    if s * dy < 0.0:
        return max(lo, ax + r * rdy), hi, empty
    return lo, min(hi, ax + r * rdy), empty


@njit(cache=True)
def _edge(ua, va, ub, vb):
    """Canonical edge a -> b: (ax, ay, dx, dy, sign, owns_boundary) for the top-left rule."""
    if ua < ub or (ua == ub and va < vb):
        s = 1.0
        ax, ay, dx, dy = ua, va, ub - ua, vb - va
    else:
        s = -1.0
        ax, ay, dx, dy = ub, vb, ua - ub, va - vb
    odx = s * dx
    ody = s * dy
    # A sample exactly on the edge counts when nudging it by (+eps, +eps^2) moves it inside.
    own = ody < 0.0 or (ody == 0.0 and odx > 0.0)
    return ax, ay, dx, dy, s, own


@njit(cache=True)
def _clip_point(verts, ip, iq, near):
    """Point where segment p (inside, z >= near) -> q (outside) meets z = near: (x, y)."""
    px, py, pz = verts[ip, 0], verts[ip, 1], verts[ip, 2]
    t = (near - pz) / (verts[iq, 2] - pz)
    return px + t * (verts[iq, 0] - px), py + t * (verts[iq, 1] - py)


@njit(cache=True)
def _raster_kernel(verts, faces, fx, fy, cx, cy, near, cull, face_offset, depth, fidx):
    n_verts = verts.shape[0]
    raster_core(verts, faces, fx, fy, cx, cy, near, cull, face_offset, depth, fidx,
                np.empty(n_verts), np.empty(n_verts), np.empty(n_verts))  # fmt: skip


@njit(cache=True)
def raster_core(verts, faces, fx, fy, cx, cy, near, cull, face_offset, depth, fidx, su, sv, siz):
    """The rasterizer's loop, for numba callers: ``su, sv, siz`` are scratch arrays of at least
    ``len(verts)`` (the vertices' screen coordinates and inverse depths)."""
    project_vertices(verts, fx, fy, cx, cy, near, su, sv, siz)
    raster_faces(verts, faces, su, sv, siz, fx, fy, cx, cy, near, cull, face_offset, depth, fidx, NO_TILES)


@njit(cache=True)
def project_vertices(verts, fx, fy, cx, cy, near, su, sv, siz):
    """Screen coordinates ``su, sv`` and inverse depth ``siz`` of the vertices in front of the near plane."""
    for i in range(verts.shape[0]):
        z = verts[i, 2]
        if z >= near:
            su[i] = fx * verts[i, 0] / z + cx
            sv[i] = fy * verts[i, 1] / z + cy
            siz[i] = 1.0 / z


@njit(cache=True)
def tile_max(depth, out):
    """``out[ty, tx]`` = the largest depth in tile (ty, tx) of ``TILE_PX`` x ``TILE_PX`` pixels
    (inf where a pixel of it is empty)."""
    height, width = depth.shape
    out[:, :] = -np.inf
    for y in range(height):
        ty = y // TILE_PX
        row = depth[y]
        for tx in range(out.shape[1]):
            m = out[ty, tx]
            for x in range(tx * TILE_PX, min(tx * TILE_PX + TILE_PX, width)):
                m = max(m, row[x])
            out[ty, tx] = m


@njit(cache=True)
def behind_tiles(u_lo, u_hi, v_lo, v_hi, z_min, tiles, width, height):
    """Is everything whose screen box is [u_lo, u_hi] x [v_lo, v_hi] (pixels) and whose depth is at
    least ``z_min`` behind the depth ``tiles`` (``tile_max``) hold, with ``OCCLUSION_MARGIN``?"""
    x_lo = max(int(math.floor(u_lo - 0.5)), 0)
    x_hi = min(int(math.ceil(u_hi - 0.5)), width - 1)
    y_lo = max(int(math.floor(v_lo - 0.5)), 0)
    y_hi = min(int(math.ceil(v_hi - 0.5)), height - 1)
    if x_lo > x_hi or y_lo > y_hi:
        return False
    z = z_min * (1.0 - OCCLUSION_MARGIN)
    for ty in range(y_lo // TILE_PX, y_hi // TILE_PX + 1):
        for tx in range(x_lo // TILE_PX, x_hi // TILE_PX + 1):
            if not (tiles[ty, tx] < z):
                return False
    return True


@njit(cache=True)
def raster_faces(verts, faces, su, sv, siz, fx, fy, cx, cy, near, cull, face_offset, depth, fidx, tiles):
    """Draw ``faces`` of camera-frame ``verts`` already projected by :func:`project_vertices`.
    ``tiles``: the ``tile_max`` table of the depth buffer as it was earlier (the buffer is no farther
    anywhere): a face wholly behind it is skipped, as it could not show (a (0, 0) table: none is)."""
    height, width = depth.shape
    use_tiles = tiles.shape[0] > 0
    pu = np.empty(4)
    pv = np.empty(4)
    piz = np.empty(4)
    inv_near = 1.0 / near
    for f in range(faces.shape[0]):
        i0, i1, i2 = faces[f, 0], faces[f, 1], faces[f, 2]
        in0, in1, in2 = verts[i0, 2] >= near, verts[i1, 2] >= near, verts[i2, 2] >= near
        if not (in0 or in1 or in2):
            continue
        if cull:
            ax, ay, az = verts[i0, 0], verts[i0, 1], verts[i0, 2]
            e1x, e1y, e1z = verts[i1, 0] - ax, verts[i1, 1] - ay, verts[i1, 2] - az
            e2x, e2y, e2z = verts[i2, 0] - ax, verts[i2, 1] - ay, verts[i2, 2] - az
            nx = e1y * e2z - e1z * e2y
            ny = e1z * e2x - e1x * e2z
            nz = e1x * e2y - e1y * e2x
            if nx * ax + ny * ay + nz * az >= 0.0:
                continue
        fid = face_offset + f
        if in0 and in1 and in2:
            u0, u1, u2 = su[i0], su[i1], su[i2]
            v0, v1, v2 = sv[i0], sv[i1], sv[i2]
            # Early rejection of triangles wholly off one side of the image.
            if (u0 < 0.0 and u1 < 0.0 and u2 < 0.0) or (u0 > width and u1 > width and u2 > width):
                continue
            if (v0 < 0.0 and v1 < 0.0 and v2 < 0.0) or (v0 > height and v1 > height and v2 > height):
                continue
            if use_tiles and abs((u1 - u0) * (v2 - v0) - (v1 - v0) * (u2 - u0)) >= 1.0:
                # every pixel's depth is at least the nearest vertex's (1/z is interpolated between them)
                z_min = min(verts[i0, 2], min(verts[i1, 2], verts[i2, 2]))
                if behind_tiles(min(u0, min(u1, u2)), max(u0, max(u1, u2)), min(v0, min(v1, v2)),
                                max(v0, max(v1, v2)), z_min, tiles, width, height):  # fmt: skip
                    continue
            _draw_triangle(u0, v0, siz[i0], u1, v1, siz[i1], u2, v2, siz[i2], fid, depth, fidx)
            continue
        # Sutherland-Hodgman against z = near; intersections are computed from the inside end, so
        # an edge shared by two faces is clipped to the same point in both.
        n = 0
        for k in range(3):
            if k == 0:
                ip, iq, pin, qin = i0, i1, in0, in1
            elif k == 1:
                ip, iq, pin, qin = i1, i2, in1, in2
            else:
                ip, iq, pin, qin = i2, i0, in2, in0
            if pin:
                pu[n], pv[n], piz[n] = su[ip], sv[ip], siz[ip]
                n += 1
                if not qin:
                    x, y = _clip_point(verts, ip, iq, near)
                    pu[n], pv[n], piz[n] = fx * x / near + cx, fy * y / near + cy, inv_near
                    n += 1
            elif qin:
                x, y = _clip_point(verts, iq, ip, near)
                pu[n], pv[n], piz[n] = fx * x / near + cx, fy * y / near + cy, inv_near
                n += 1
        for t in range(1, n - 1):
            _draw_triangle(
                pu[0], pv[0], piz[0], pu[t], pv[t], piz[t], pu[t + 1], pv[t + 1], piz[t + 1],
                fid, depth, fidx,
            )  # fmt: skip


# ---------------------------------------------------------------------------------------------
# public wrappers
# ---------------------------------------------------------------------------------------------


def _out_buffer(buf, name: str, empty, dtype, height_px: int, width_px: int) -> np.ndarray:
    """A caller's output buffer, checked, or a new one filled with ``empty``."""
    if buf is None:
        return np.full((height_px, width_px), empty, dtype=dtype)
    if (
        not isinstance(buf, np.ndarray)
        or buf.shape != (height_px, width_px)
        or buf.dtype != dtype
        or not buf.flags.c_contiguous
        or not buf.flags.writeable
    ):
        raise RasterError(f"{name} must be a writeable C-contiguous (H, W) {np.dtype(dtype).name} array")
    return buf


def _check_inputs(vertices_cam, faces, K, width_px, height_px, near_m, depth_out, face_out, face_offset):
    v = np.ascontiguousarray(vertices_cam, dtype=np.float64)
    if v.ndim != 2 or v.shape[1] != 3:
        raise RasterError(f"vertices_cam must have shape (V, 3), got {v.shape}")
    f = np.asarray(faces)
    if f.size == 0:
        f = f.reshape(0, 3)
    if f.ndim != 2 or f.shape[1] != 3 or not np.issubdtype(f.dtype, np.integer):
        raise RasterError(f"faces must be an integer array of shape (F, 3), got {f.dtype} {f.shape}")
    if f.size and (f.min() < 0 or f.max() >= v.shape[0]):
        raise RasterError("faces index outside the vertex array")
    f = np.ascontiguousarray(f, dtype=np.int32)
    k = np.asarray(K, dtype=np.float64)
    if k.shape != (3, 3) or k[0, 1] != 0.0 or k[1, 0] != 0.0 or k[0, 0] <= 0.0 or k[1, 1] <= 0.0:
        raise RasterError("K must be a (3, 3) pinhole matrix without skew and with positive focals")
    width_px, height_px = int(width_px), int(height_px)
    if width_px <= 0 or height_px <= 0:
        raise RasterError(f"image size must be positive, got {width_px}x{height_px}")
    if not near_m > 0.0:
        raise RasterError(f"near_m must be > 0, got {near_m}")
    if face_offset < 0:
        raise RasterError(f"face_offset must be >= 0, got {face_offset}")
    if f.shape[0] and face_offset + f.shape[0] - 1 > np.iinfo(np.int32).max:
        raise RasterError("face indices overflow int32")
    depth_out = _out_buffer(depth_out, "depth_out", EMPTY_DEPTH, np.float32, height_px, width_px)
    face_out = _out_buffer(face_out, "face_out", EMPTY_FACE, np.int32, height_px, width_px)
    return v, f, k, width_px, height_px, depth_out, face_out


def rasterize(
    vertices_cam: np.ndarray,
    faces: np.ndarray,
    K: np.ndarray,
    width_px: int,
    height_px: int,
    near_m: float = 0.1,
    cull_backfaces: bool = False,
    depth_out: np.ndarray | None = None,
    face_out: np.ndarray | None = None,
    face_offset: int = 0,
) -> tuple[np.ndarray, np.ndarray]:
    """Z-buffer a triangle mesh given in the camera frame.

    Args:
        vertices_cam: ``(V, 3)`` float32/64 vertices in the camera frame, metres.
        faces: ``(F, 3)`` integer vertex indices.
        K: ``(3, 3)`` pinhole intrinsics (no skew), pixels.
        width_px, height_px: image size.
        near_m: near clipping plane, metres (> 0).
        cull_backfaces: draw only faces counter-clockwise as seen from the camera.
        depth_out: optional ``(H, W) float32`` buffer to draw into (updated in place).
        face_out: optional ``(H, W) int32`` buffer to draw into (updated in place).
        face_offset: added to the face indices written into ``face_out``.

    Returns:
        ``depth (H, W) float32`` (z along the optical axis; inf where nothing) and
        ``face_index (H, W) int32`` (``face_offset + f`` of the front face; -1 where nothing). These
        are ``depth_out`` / ``face_out`` when given.
    """
    v, f, k, w, h, depth, fidx = _check_inputs(
        vertices_cam, faces, K, width_px, height_px, near_m, depth_out, face_out, face_offset
    )
    if f.shape[0]:
        _raster_kernel(
            v, f, k[0, 0], k[1, 1], k[0, 2], k[1, 2], float(near_m), bool(cull_backfaces),
            int(face_offset), depth, fidx,
        )  # fmt: skip
    return depth, fidx


# ---------------------------------------------------------------------------------------------
# slow numpy reference
# ---------------------------------------------------------------------------------------------


def _reference_clip(tri: np.ndarray, near: float) -> list[tuple[float, float, float]]:
    """Clip a camera-frame triangle (3, 3) against z >= near: list of (x, y, z) polygon vertices."""
    out: list[tuple[float, float, float]] = []
    for k in range(3):
        p, q = tri[k], tri[(k + 1) % 3]
        pin, qin = p[2] >= near, q[2] >= near
        if pin:
            out.append((float(p[0]), float(p[1]), float(p[2])))
        if pin != qin:
            a, b = (p, q) if pin else (q, p)  # from the inside end
            t = (near - a[2]) / (b[2] - a[2])
            out.append((float(a[0] + t * (b[0] - a[0])), float(a[1] + t * (b[1] - a[1])), near))
    return out


def _reference_edge(a: np.ndarray, b: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """Oriented edge function of screen edge a -> b at pixel centres ``(H, W)``, evaluated from the
    edge's lexicographically smaller end (the kernel's canonical order)."""
    swap = not (a[0] < b[0] or (a[0] == b[0] and a[1] < b[1]))
    lo, hi = (b, a) if swap else (a, b)
    e = (hi[0] - lo[0]) * (py - lo[1]) - (hi[1] - lo[1]) * (px - lo[0])
    return -e if swap else e


def rasterize_reference(
    vertices_cam: np.ndarray,
    faces: np.ndarray,
    K: np.ndarray,
    width_px: int,
    height_px: int,
    near_m: float = 0.1,
    cull_backfaces: bool = False,
    depth_out: np.ndarray | None = None,
    face_out: np.ndarray | None = None,
    face_offset: int = 0,
) -> tuple[np.ndarray, np.ndarray]:
    """Slow numpy version of :func:`rasterize` with the same conventions: every pixel centre of the
    image is tested against every (clipped) triangle by its barycentric coordinates (the same
    canonical edge functions, so coverage is bit-identical). Depth comes from the barycentric
    weights, where the kernel evaluates the affine 1/z plane: equal to ~1e-7 relative."""
    v, f, k, w, h, depth, fidx = _check_inputs(
        vertices_cam, faces, K, width_px, height_px, near_m, depth_out, face_out, face_offset
    )
    fx, fy, cx, cy = k[0, 0], k[1, 1], k[0, 2], k[1, 2]
    py, px = np.meshgrid(np.arange(h) + 0.5, np.arange(w) + 0.5, indexing="ij")  # (H, W)
    for fi, tri_idx in enumerate(f):
        tri = v[tri_idx]  # (3, 3)
        if cull_backfaces:
            normal = np.cross(tri[1] - tri[0], tri[2] - tri[0])
            if float(normal @ tri[0]) >= 0.0:
                continue
        poly = _reference_clip(tri, near_m)
        # Project exactly as the kernel does: (f x) / z + c.
        scr = [(fx * x / z + cx, fy * y / z + cy, 1.0 / z) for x, y, z in poly]
        for t in range(1, len(scr) - 1):
            p0, p1, p2 = np.array(scr[0]), np.array(scr[t]), np.array(scr[t + 1])
            area = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0])
            if area == 0.0 or not np.isfinite(area):
                continue
            if area < 0.0:
                p1, p2, area = p2, p1, -area
            verts = (p0, p1, p2)
            inside = np.ones((h, w), dtype=bool)
            es = []
            for j in range(3):
                a, b = verts[(j + 1) % 3], verts[(j + 2) % 3]  # the edge opposite vertex j
                e = _reference_edge(a, b, px, py)
                odx, ody = b[0] - a[0], b[1] - a[1]
                owns = ody < 0.0 or (ody == 0.0 and odx > 0.0)
                inside &= (e > 0.0) | ((e == 0.0) & owns)
                es.append(e)
            inv_z = (es[0] * p0[2] + es[1] * p1[2] + es[2] * p2[2]) * (1.0 / area)
            with np.errstate(divide="ignore", invalid="ignore"):
                d = (1.0 / inv_z).astype(np.float32)
            fid = face_offset + fi
            win = inside & ((d < depth) | ((d == depth) & (fid < fidx)))
            depth[win] = d[win]
            fidx[win] = fid
    return depth, fidx

"""Deferred shading: per-pixel face attributes + depth -> RGB, with the weather's sky, sun and fog.

The rasterizer leaves, per pixel, the index of the front face and its depth along the optical axis;
here each pixel gets its face's label / base colour / material / normal, its world position
(reconstructed from depth), a procedural texture (hash noise on the world position), Lambert sun
light plus sky-tinted ambient, wet-road darkening and sky reflection, and exponential fog. Pixels
without a face get the sky (zenith-to-horizon gradient, clouds, sun disc and glow). Rain streaks are
drawn last, from a generator seeded by (seed, step, camera).

Everything is deterministic; the only randomness is the rain, from its explicit seed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from harness.core.config import Weather

SKY_DEPTH_M = 1000.0


@dataclass(frozen=True)
class Lighting:
    """Weather turned into shading constants (colours as float 0-1 RGB, directions unit (3,) world).

    params (24,) float64 packs everything for the kernel (see ``lighting_from_weather``)."""

    sun_dir: np.ndarray
    params: np.ndarray
    rain_intensity: float


def sun_direction(elevation_deg: float, azimuth_deg: float) -> np.ndarray:
    """(3,) unit vector towards the sun in the world frame (x east, y north, z up).

    ``azimuth_deg`` is the compass bearing the light comes from (0 = north, 90 = east)."""
    el, az = math.radians(elevation_deg), math.radians(azimuth_deg)
    return np.array([math.sin(az) * math.cos(el), math.cos(az) * math.cos(el), math.sin(el)])


def lighting_from_weather(w: Weather) -> Lighting:
    """Pack a ``Weather`` into the shading kernel's parameter vector."""
    sun = sun_direction(w.sun_elevation_deg, w.sun_azimuth_deg)
    p = np.zeros(24)
    p[0:3] = np.asarray(w.sun_color) / 255.0
    p[3] = w.sun_intensity
    p[4] = w.ambient
    p[5:8] = np.asarray(w.sky_zenith) / 255.0
    p[8:11] = np.asarray(w.sky_horizon) / 255.0
    p[11] = w.cloudiness
    p[12] = w.fog_density
    p[13:16] = np.asarray(w.fog_color) / 255.0
    p[16] = w.wetness
    p[17] = w.rain_intensity
    p[18:21] = sun
    return Lighting(sun_dir=sun, params=p, rain_intensity=float(w.rain_intensity))


# ------------------------------------------------------------------------------------- noise


@njit(cache=True, inline="always")
def _hash3(ix, iy, iz):
    """Integer lattice hash -> float in [0, 1)."""
    h = (ix * 73856093) ^ (iy * 19349663) ^ (iz * 83492791)
    h = h & 0xFFFFFFFF
    h = ((h >> 16) ^ h) * 0x45D9F3B
    h = h & 0xFFFFFFFF
    h = ((h >> 16) ^ h) * 0x45D9F3B
    h = h & 0xFFFFFFFF
    h = (h >> 16) ^ h
    return (h & 0xFFFFFF) / 16777216.0


@njit(cache=True)
def _cell(x, y, z, scale):
    return _hash3(int(math.floor(x * scale)), int(math.floor(y * scale)), int(math.floor(z * scale)))


@njit(cache=True)
def _vnoise2(x, y, seed):
    """Smooth 2-D value noise in [0, 1)."""
    ix, iy = math.floor(x), math.floor(y)
    fx, fy = x - ix, y - iy
    fx = fx * fx * (3.0 - 2.0 * fx)
    fy = fy * fy * (3.0 - 2.0 * fy)
    i, j = int(ix), int(iy)
    a = _hash3(i, j, seed)
    b = _hash3(i + 1, j, seed)
    c = _hash3(i, j + 1, seed)
    d = _hash3(i + 1, j + 1, seed)
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy


@njit(cache=True)
def _sky(dx, dy, dz, p, clouds=True):
    """Sky colour (r, g, b) of a world view direction (unit); ``clouds=False`` for reflections."""
    zen_r, zen_g, zen_b = p[5], p[6], p[7]
    hor_r, hor_g, hor_b = p[8], p[9], p[10]
    cloud = p[11]
    el = math.asin(max(-1.0, min(1.0, dz)))
    if el >= 0.0:
        t = math.sqrt(el / (0.5 * math.pi))
    else:
        t = 0.0
    r = hor_r + (zen_r - hor_r) * t
    g = hor_g + (zen_g - hor_g) * t
    b = hor_b + (zen_b - hor_b) * t
    if el < 0.0:  # below the horizon (beyond the map): haze towards the fog colour
        k = min(1.0, -el * 4.0)
        r += (p[13] * 0.8 - r) * k
        g += (p[14] * 0.8 - g) * k
        b += (p[15] * 0.8 - b) * k
    # sun glow and disc
    cs = dx * p[18] + dy * p[19] + dz * p[20]
    clear = 1.0 - cloud
    if cs > 0.0:
        c2 = cs * cs
        c8 = c2 * c2 * c2 * c2
        c64 = c8 * c8
        c64 = c64 * c64
        c64 = c64 * c64
        glow = c8 * 0.25 + c64 * 0.45
        g_amt = glow * (0.3 + 0.7 * clear) * p[3]
        r += p[0] * g_amt
        g += p[1] * g_amt
        b += p[2] * g_amt
        if cs > 0.99993 and clear > 0.1:
            r, g, b = 1.0, 0.97, 0.9
    # clouds on a plane 1 km up
    if clouds and dz > 0.01 and cloud > 0.0:
        u = dx / dz * 1.6
        v = dy / dz * 1.6
        n = 0.55 * _vnoise2(u, v, 7) + 0.3 * _vnoise2(u * 2.7, v * 2.7, 11) + 0.15 * _vnoise2(u * 7.0, v * 7.0, 13)
        lo = 1.0 - cloud - 0.15
        c = min(1.0, max(0.0, (n - lo) / 0.3))
        c *= min(1.0, dz * 6.0)
        shade = 0.95 - 0.45 * cloud
        lit = 0.5 + 0.5 * p[3]
        cr = shade * (0.75 + 0.25 * p[0]) * lit
        cg = shade * (0.75 + 0.25 * p[1]) * lit
        cb = shade * (0.75 + 0.25 * p[2]) * lit
        r += (cr - r) * c * 0.9
        g += (cg - g) * c * 0.9
        b += (cb - b) * c * 0.9
    # heavy weather: the horizon disappears into the fog
    f = min(1.0, p[12] * 60.0) * (1.0 - min(1.0, max(0.0, el) * 3.0))
    r += (p[13] - r) * f
    g += (p[14] - g) * f
    b += (p[15] - b) * f
    return r, g, b


# ------------------------------------------------------------------------------------- kernel

# material ids (mirrors render.scene)
_ASPHALT, _PAINT, _CONCRETE, _CURB, _GRASS, _BARK, _LEAVES, _METAL = 0, 1, 2, 3, 4, 5, 6, 7
_ROOF, _GLASS, _LAMP, _CAR_PAINT, _TIRE, _CLOTH, _SKIN, _SIGN = 8, 9, 10, 11, 12, 13, 14, 15
_FACADE0 = 16


@njit(cache=True, fastmath=True)
def _shade_kernel(fidx, depth, n_static, s_color, s_mat, s_normal, a_color, a_mat, a_normal,
                  lamp_of_face, lamp_rgb, cam_rot, cam_pos, fx, fy, cx, cy, p, out):  # fmt: skip
    """fidx / depth (H, W) from the rasterizer; face f < n_static is static face f, else actor face
    f - n_static. cam_rot (3, 3) camera -> world rotation, cam_pos (3,). out (H, W, 3) u8."""
    height, width = fidx.shape
    sun_x, sun_y, sun_z = p[18], p[19], p[20]
    wet = p[16]
    fog_d = p[12]
    amb = p[4]
    # ambient: sky-tinted, normalised to the sky's brightness
    sky_r = 0.5 * (p[5] + p[8])
    sky_g = 0.5 * (p[6] + p[9])
    sky_b = 0.5 * (p[7] + p[10])
    m = max(sky_r, max(sky_g, sky_b), 1e-3)
    amb_r = amb * (0.55 + 0.45 * sky_r / m)
    amb_g = amb * (0.55 + 0.45 * sky_g / m)
    amb_b = amb * (0.55 + 0.45 * sky_b / m)
    sun_k = p[3] * (1.0 - 0.5 * p[11])
    for y in range(height):
        for x in range(width):
            # view ray through the pixel centre (camera z = 1), in the world frame
            rx = (x + 0.5 - cx) / fx
            ry = (y + 0.5 - cy) / fy
            wx = cam_rot[0, 0] * rx + cam_rot[0, 1] * ry + cam_rot[0, 2]
            wy = cam_rot[1, 0] * rx + cam_rot[1, 1] * ry + cam_rot[1, 2]
            wz = cam_rot[2, 0] * rx + cam_rot[2, 1] * ry + cam_rot[2, 2]
            inv = 1.0 / math.sqrt(wx * wx + wy * wy + wz * wz)
            dx, dy, dz = wx * inv, wy * inv, wz * inv
            f = fidx[y, x]
            if f < 0:
                r, g, b = _sky(dx, dy, dz, p)
            else:
                z = depth[y, x]
                px = cam_pos[0] + wx * z
                py = cam_pos[1] + wy * z
                pz = cam_pos[2] + wz * z
                dist = z / inv
                if f < n_static:
                    gf = f
                    br, bg, bb = s_color[gf, 0], s_color[gf, 1], s_color[gf, 2]
                    mat = s_mat[gf]
                    nx, ny, nz = s_normal[gf, 0], s_normal[gf, 1], s_normal[gf, 2]
                    lamp = lamp_of_face[gf]
                    if lamp >= 0:
                        br, bg, bb = lamp_rgb[lamp, 0], lamp_rgb[lamp, 1], lamp_rgb[lamp, 2]
                else:
                    af = f - n_static
                    br, bg, bb = a_color[af, 0], a_color[af, 1], a_color[af, 2]
                    mat = a_mat[af]
                    nx, ny, nz = a_normal[af, 0], a_normal[af, 1], a_normal[af, 2]
                cr = br / 255.0
                cg = bg / 255.0
                cb = bb / 255.0
                # two-sided: the normal faces the viewer
                if nx * dx + ny * dy + nz * dz > 0.0:
                    nx, ny, nz = -nx, -ny, -nz
                tex = 1.0
                spec = 0.0  # strength of the sky / sun reflection
                surface_wet = 0.0
                emissive = False
                if mat == _ASPHALT:
                    tex = 0.88 + 0.18 * _cell(px, py, 0.0, 16.0) + 0.16 * (_vnoise2(px * 0.25, py * 0.25, 3) - 0.5)
                    surface_wet = wet
                elif mat == _PAINT:
                    tex = 0.92 + 0.1 * _cell(px, py, 0.0, 5.0)
                    surface_wet = wet * 0.8
                elif mat == _CONCRETE:
                    jx = px * 0.5 - math.floor(px * 0.5)
                    jy = py * 0.5 - math.floor(py * 0.5)
                    tex = 0.9 + 0.14 * _cell(px, py, 0.0, 4.0)
                    if jx < 0.025 or jy < 0.025:
                        tex *= 0.78
                    surface_wet = wet * 0.7
                elif mat == _CURB:
                    tex = 0.9 + 0.1 * _cell(px, py, pz, 3.0)
                    surface_wet = wet * 0.5
                elif mat == _GRASS:
                    n1 = _vnoise2(px * 0.15, py * 0.15, 5)
                    tex = 0.72 + 0.45 * n1 + 0.2 * (_cell(px, py, 0.0, 3.0) - 0.5)
                    cr *= 0.9 + 0.3 * n1
                    surface_wet = wet * 0.4
                elif mat == _LEAVES:
                    tex = 0.6 + 0.65 * _cell(px, py, pz, 2.5) * (0.6 + 0.4 * _cell(px, py, pz, 6.0))
                elif mat == _BARK:
                    tex = 0.8 + 0.3 * _cell(px * 6.0, py * 6.0, pz * 0.5, 1.0)
                elif mat == _ROOF:
                    tex = 0.85 + 0.2 * _cell(px, py, 0.0, 1.5)
                elif mat >= _FACADE0 and nz * nz < 0.25:
                    style = mat - _FACADE0
                    hn = math.sqrt(nx * nx + ny * ny) + 1e-9
                    s_along = (-ny * px + nx * py) / hn
                    floor_h = 3.0 + 0.15 * style
                    col_w = 2.4 + 0.35 * (style % 3)
                    fu = s_along / col_w - math.floor(s_along / col_w)
                    fv = pz / floor_h - math.floor(pz / floor_h)
                    if style == 5:
                        win = fu > 0.06 and fv > 0.08
                    else:
                        win = 0.22 < fu < 0.78 and 0.3 < fv < 0.82 and pz > 1.2
                    if win:
                        fl = int(math.floor(pz / floor_h))
                        cl = int(math.floor(s_along / col_w))
                        lit_w = _hash3(cl, fl, style + 17)
                        cr, cg, cb = 0.16 + 0.08 * lit_w, 0.2 + 0.08 * lit_w, 0.26 + 0.06 * lit_w
                        spec = 0.55
                    else:
                        tex = 0.92 + 0.12 * _cell(px, py, pz, 2.0)
                elif mat == _GLASS:
                    spec = 0.5
                elif mat == _CAR_PAINT:
                    spec = 0.12
                elif mat == _METAL:
                    spec = 0.05
                elif mat == _LAMP:
                    emissive = True
                cr *= tex
                cg *= tex
                cb *= tex
                if surface_wet > 0.0 and nz > 0.7:
                    # wet: darker, lower contrast, and a mirror of the sky at grazing angles
                    k = surface_wet
                    mean = (cr + cg + cb) / 3.0
                    cr = (cr + (mean - cr) * 0.3 * k) * (1.0 - 0.45 * k)
                    cg = (cg + (mean - cg) * 0.3 * k) * (1.0 - 0.45 * k)
                    cb = (cb + (mean - cb) * 0.3 * k) * (1.0 - 0.45 * k)
                    spec = max(spec, 0.85 * k)
                if emissive:
                    r, g, b = cr * 1.1, cg * 1.1, cb * 1.1
                else:
                    ndl = nx * sun_x + ny * sun_y + nz * sun_z
                    diff = sun_k * max(0.0, ndl)
                    hemi = 0.8 + 0.2 * nz
                    r = cr * (amb_r * hemi + diff * p[0])
                    g = cg * (amb_g * hemi + diff * p[1])
                    b = cb * (amb_b * hemi + diff * p[2])
                    if spec > 0.0:
                        cos_v = -(dx * nx + dy * ny + dz * nz)
                        om = 1.0 - cos_v
                        fres = 0.04 + 0.96 * om * om * om * om * om
                        # reflected view direction
                        rdx = dx + 2.0 * cos_v * nx
                        rdy = dy + 2.0 * cos_v * ny
                        rdz = dz + 2.0 * cos_v * nz
                        sr, sg, sb = _sky(rdx, rdy, abs(rdz), p, False)
                        k = spec * min(1.0, fres * 2.5)
                        r += (sr - r) * k
                        g += (sg - g) * k
                        b += (sb - b) * k
                        hl = rdx * sun_x + rdy * sun_y + rdz * sun_z
                        if hl > 0.0:
                            h2 = hl * hl
                            h8 = h2 * h2
                            h8 = h8 * h8
                            h64 = h8 * h8
                            h64 = h64 * h64
                            h64 = h64 * h64
                            gl = spec * sun_k * h64 * 1.5
                            r += gl * p[0]
                            g += gl * p[1]
                            b += gl * p[2]
                # fog by distance
                t = math.exp(-fog_d * dist)
                r = r * t + p[13] * (1.0 - t)
                g = g * t + p[14] * (1.0 - t)
                b = b * t + p[15] * (1.0 - t)
            out[y, x, 0] = np.uint8(min(255.0, max(0.0, r * 255.0 + 0.5)))
            out[y, x, 1] = np.uint8(min(255.0, max(0.0, g * 255.0 + 0.5)))
            out[y, x, 2] = np.uint8(min(255.0, max(0.0, b * 255.0 + 0.5)))


@njit(cache=True)
def _rain_kernel(img, xs, ys, lens, alphas, slope, color):
    """Blend slanted one-pixel streaks into ``img (H, W, 3) uint8`` in place."""
    height, width = img.shape[0], img.shape[1]
    for k in range(xs.shape[0]):
        n = int(lens[k])
        for i in range(n):
            yy = int(ys[k]) + i
            xx = int(xs[k] + slope * i)
            if 0 <= yy < height and 0 <= xx < width:
                a = alphas[k] * (1.0 - abs(2.0 * i / max(n - 1, 1) - 1.0) * 0.5)
                for c in range(3):
                    img[yy, xx, c] = np.uint8(img[yy, xx, c] * (1.0 - a) + color[c] * a + 0.5)


def add_rain(img: np.ndarray, rain_intensity: float, seed: int, step: int, camera_index: int) -> None:
    """Draw rain streaks over ``img (H, W, 3) uint8`` in place; the streaks come from a generator
    seeded by (seed, step, camera_index) and their number grows with ``rain_intensity``."""
    if rain_intensity <= 0.0:
        return
    h, w = img.shape[:2]
    rng = np.random.default_rng([abs(int(seed)), abs(int(step)), int(camera_index), 7177])
    n = int(round(rain_intensity * 0.006 * h * w))
    xs = rng.uniform(-0.2 * w, w, n)
    ys = rng.uniform(-0.1 * h, h, n)
    lens = rng.uniform(0.03, 0.09, n) * h
    alphas = rng.uniform(0.12, 0.32, n) * (0.5 + 0.5 * rain_intensity)
    _rain_kernel(img, xs, ys, lens, alphas, 0.18, np.array([205.0, 210.0, 215.0]))


def shade(fidx, depth, n_static, static_attrs, actor_attrs, lamp_of_face, lamp_rgb,
          camera_to_world, K, lighting: Lighting) -> np.ndarray:  # fmt: skip
    """RGB image ``(H, W, 3) uint8`` of one camera.

    Args:
        fidx, depth: ``(H, W)`` int32 face index / float32 depth from the rasterizer: static face
            ``f < n_static``, else actor face ``f - n_static``.
        static_attrs, actor_attrs: (color (F, 3) uint8, material (F,) uint8, normal (F, 3) float32).
        lamp_of_face: ``(F_static,)`` int32 lamp index or -1; lamp_rgb ``(N, 3)`` uint8.
        camera_to_world: ``(4, 4)``; K ``(3, 3)``.
    """
    h, w = fidx.shape
    out = np.empty((h, w, 3), dtype=np.uint8)
    rot = np.ascontiguousarray(camera_to_world[:3, :3], dtype=np.float64)
    pos = np.ascontiguousarray(camera_to_world[:3, 3], dtype=np.float64)
    sc, sm, sn = static_attrs
    ac, am, an = actor_attrs
    _shade_kernel(fidx, depth, int(n_static), sc, sm, sn, ac, am, an, lamp_of_face,
                  np.ascontiguousarray(lamp_rgb, dtype=np.uint8).reshape(-1, 3), rot, pos,
                  float(K[0, 0]), float(K[1, 1]), float(K[0, 2]), float(K[1, 2]), lighting.params, out)  # fmt: skip
    return out

"""Deferred shading: per-pixel face index + depth -> RGB, with the weather's sky, sun and fog.

The rasterizer leaves, per pixel, the index of the front face and its depth along the optical axis.
Everything about a face that does not depend on the pixel is baked once per weather into a *face
record* of four uint32 words (``face_records``): its lit colour (base colour x sun and sky-tinted
ambient light, wet-ground darkening), the light on it, its reflection strength, its normal and its
texture (atlas layer, contrast, texels per metre). Textures are tiles baked once: an atlas of
periodic noise layers (grain, paving slabs, facades with windows) sampled at the pixel's world
position projected onto the face's plane, and a periodic cloud layer sampled on a plane 1 km up.
The sky (a gradient by the square root of the ray's height, haze below the horizon, the sun's glow
and disc, the horizon lost in the fog) and the fog (exp(-density x distance) as
(1 - x / 256) ^ 256) are arithmetic.

The per-pixel kernel is one branch-free loop (every pixel computes both the surface and the sky
and selects one), which LLVM vectorises (``prange`` over rows is what tells it the arrays do not
alias; ``render.jit`` lets it use 512-bit vectors): view ray, world position from depth, one
texel, the sky's reflection at grazing angles (fresnel, no clouds), the sun's highlight, fog. Rain
streaks are drawn last, from a generator seeded by (seed, step, camera).

Everything is deterministic; the only randomness is the rain, from its explicit seed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np
from numba import njit, prange

from sumodrive.harness.core.config import Weather
from sumodrive.render.jit import cached_first

SKY_DEPTH_M = 1000.0

# material ids (mirrors render.scene)
_ASPHALT, _PAINT, _CONCRETE, _CURB, _GRASS, _BARK, _LEAVES, _METAL = 0, 1, 2, 3, 4, 5, 6, 7
_ROOF, _GLASS, _LAMP, _CAR_PAINT, _TIRE, _CLOTH, _SKIN, _SIGN = 8, 9, 10, 11, 12, 13, 14, 15
_FACADE0 = 16
_N_STYLES = 6
_N_MATERIALS = _FACADE0 + _N_STYLES

# ------------------------------------------------------------------------------------- tables

TILE = 256  #: texels per side of an atlas layer (periodic)
CLOUD_TILE = 512  #: texels per side of the cloud layer (periodic)
CLOUD_TEXELS_PER_UNIT = 32.0  #: cloud-plane units (1.6 per unit of dx / dz) per texel row
LAYER_GRAIN, LAYER_SLABS, LAYER_FACADE, LAYER_GLASS_FACADE = 0, 1, 2, 3
WINDOW = 2.0  #: atlas values >= WINDOW are windows of brightness value - WINDOW
WINDOW_CELL = 16  #: texels per window cell (one storey x one column of a facade)
SLAB = 32  #: texels per paving slab
ATLAS_STEPS = 64.0  #: atlas codes per unit of texel value


def _hash(i: np.ndarray, j: np.ndarray, seed: int) -> np.ndarray:
    """Integer lattice hash of (i, j, seed) -> float64 in [0, 1)."""
    i = np.asarray(i, np.int64).astype(np.uint32)
    j = np.asarray(j, np.int64).astype(np.uint32)
    h = (i * np.uint32(73856093)) ^ (j * np.uint32(19349663)) ^ np.uint32((seed * 83492791) & 0xFFFFFFFF)
    h = ((h >> np.uint32(16)) ^ h) * np.uint32(0x45D9F3B)
    h = ((h >> np.uint32(16)) ^ h) * np.uint32(0x45D9F3B)
    h = (h >> np.uint32(16)) ^ h
    return (h & np.uint32(0xFFFFFF)).astype(np.float64) / 16777216.0


def periodic_value_noise(n: int, cells: int, seed: int) -> np.ndarray:
    """(n, n) smooth value noise in [0, 1) on a lattice of ``cells`` x ``cells`` that wraps around."""
    t = (np.arange(n) + 0.5) * cells / n
    i = np.floor(t).astype(np.int64)
    f = t - i
    f = f * f * (3.0 - 2.0 * f)
    i0, i1 = i % cells, (i + 1) % cells
    a = _hash(i0[:, None], i0[None, :], seed)
    b = _hash(i1[:, None], i0[None, :], seed)
    c = _hash(i0[:, None], i1[None, :], seed)
    d = _hash(i1[:, None], i1[None, :], seed)
    fu, fv = f[:, None], f[None, :]
    return (a * (1 - fu) + b * fu) * (1 - fv) + (c * (1 - fu) + d * fu) * fv


@lru_cache(maxsize=1)
def texture_atlas() -> np.ndarray:
    """(4, TILE, TILE) uint8 periodic layers, indexed [layer, u texel, v texel], of values
    ``code / ATLAS_STEPS - 1`` (uint8 keeps the atlas in the cache):

    * grain: cell noise per texel mixed with smooth patches 16 texels across, in [0, 1);
    * slabs: the grain with a joint line (value -1) every ``SLAB`` texels both ways;
    * facade: windows in the middle of each ``WINDOW_CELL`` cell above its sill (value WINDOW + a
      per-window brightness), the grain between them;
    * glass facade: a thin frame around each cell, glass (windows) inside.
    """
    ij = np.arange(TILE)
    grain = 0.55 * _hash(ij[:, None], ij[None, :], 1) + 0.45 * periodic_value_noise(TILE, TILE // 16, 2)
    slabs = grain.copy()
    joint = (ij % SLAB) == 0
    slabs[joint, :] = -1.0
    slabs[:, joint] = -1.0
    fu = ((ij % WINDOW_CELL) + 0.5) / WINDOW_CELL
    cell = ij // WINDOW_CELL
    lit = _hash(cell[:, None], cell[None, :], 17)
    win = ((fu > 0.22) & (fu < 0.78))[:, None] & ((fu > 0.3) & (fu < 0.82))[None, :]
    facade = np.where(win, WINDOW + lit, grain)
    glass = np.where((fu > 0.06)[:, None] & (fu > 0.08)[None, :], WINDOW + lit, grain)
    layers = np.stack([grain, slabs, facade, glass])
    return np.ascontiguousarray(np.clip(np.round((layers + 1.0) * ATLAS_STEPS), 0, 255), dtype=np.uint8)


@lru_cache(maxsize=1)
def cloud_tile() -> np.ndarray:
    """(CLOUD_TILE, CLOUD_TILE) float32 periodic cloud density in [0, 1): three octaves of value noise."""
    units = CLOUD_TILE / CLOUD_TEXELS_PER_UNIT  # the tile's period in cloud-plane units
    n = CLOUD_TILE
    c = (
        0.55 * periodic_value_noise(n, int(units), 7)
        + 0.3 * periodic_value_noise(n, int(round(units * 2.7)), 11)
        + 0.15 * periodic_value_noise(n, int(units * 7), 13)
    )
    return np.ascontiguousarray(c, dtype=np.float32)


# ------------------------------------------------------------------------------------- weather

# scalar parameters of the kernel (indices into Lighting.params)
_P_SUN = 0  # 0-2 sun colour
_P_SUN_DIR = 3  # 3-5 unit vector towards the sun
_P_FOG_RGB = 6  # 6-8 fog colour
_P_CLOUD_RGB = 9  # 9-11 lit cloud colour
_P_ZENITH = 12  # 12-14 sky colour at the zenith
_P_HORIZON = 15  # 15-17 sky colour at the horizon
_P_GLOW = 18  # sun glow strength in the sky
_P_SUN_K = 19  # direct sun strength (highlights)
_P_CLOUD_LO = 20  # cloud density below which the sky is clear
_P_CLOUD_ON = 21  # 1 where the weather has clouds
_P_DISC = 22  # 1 where the sun's disc shows
_P_FOG_D = 23  # fog density [1/m]
_P_HORIZON_FOG = 24  # how much of the horizon the fog hides
_N_PARAMS = 25


@dataclass(frozen=True)
class Lighting:
    """A weather turned into the kernel's constants: params (_N_PARAMS,) float32 and the sun
    direction (3,) in the world frame; ``weather`` for the face records."""

    weather: Weather
    sun_dir: np.ndarray
    params: np.ndarray
    rain_intensity: float


def sun_direction(elevation_deg: float, azimuth_deg: float) -> np.ndarray:
    """(3,) unit vector towards the sun in the world frame (x east, y north, z up).

    ``azimuth_deg`` is the compass bearing the light comes from (0 = north, 90 = east)."""
    el, az = math.radians(elevation_deg), math.radians(azimuth_deg)
    return np.array([math.sin(az) * math.cos(el), math.cos(az) * math.cos(el), math.sin(el)])


def _rgb(c) -> np.ndarray:
    return np.asarray(c, np.float64) / 255.0


@lru_cache(maxsize=16)
def lighting_from_weather(w: Weather) -> Lighting:
    """The shading constants of a weather (cached: weathers are few and frozen)."""
    sun = sun_direction(w.sun_elevation_deg, w.sun_azimuth_deg)
    clear = 1.0 - w.cloudiness
    p = np.zeros(_N_PARAMS)
    p[_P_SUN : _P_SUN + 3] = _rgb(w.sun_color)
    p[_P_SUN_DIR : _P_SUN_DIR + 3] = sun
    p[_P_FOG_RGB : _P_FOG_RGB + 3] = _rgb(w.fog_color)
    shade, lit = 0.95 - 0.45 * w.cloudiness, 0.5 + 0.5 * w.sun_intensity
    p[_P_CLOUD_RGB : _P_CLOUD_RGB + 3] = shade * (0.75 + 0.25 * _rgb(w.sun_color)) * lit
    p[_P_ZENITH : _P_ZENITH + 3] = _rgb(w.sky_zenith)
    p[_P_HORIZON : _P_HORIZON + 3] = _rgb(w.sky_horizon)
    p[_P_GLOW] = (0.3 + 0.7 * clear) * w.sun_intensity
    p[_P_SUN_K] = w.sun_intensity * (1.0 - 0.5 * w.cloudiness)
    p[_P_CLOUD_LO] = 1.0 - w.cloudiness - 0.15
    p[_P_CLOUD_ON] = 1.0 if w.cloudiness > 0.0 else 0.0
    p[_P_DISC] = 1.0 if clear > 0.1 else 0.0
    p[_P_FOG_D] = w.fog_density
    p[_P_HORIZON_FOG] = min(1.0, w.fog_density * 60.0)
    return Lighting(w, sun, p.astype(np.float32), float(w.rain_intensity))


# ------------------------------------------------------------------------------------- face records
#
# A face record is four uint32 words, so that a pixel fetches its face in four loads:
#   0: lit colour of the untextured face, r g b 10 bits each over [0, LIT_MAX), and the atlas layer (2 bits);
#   1: the light falling on it (what a window's colour is multiplied by), r g b 8 bits over
#      [0, LIT_MAX), and its reflection strength (8 bits over [0, 1]);
#   2: unit normal, x y z 10 bits each over [-1, 1], and 1 bit: windows down to the ground (glass facades);
#   3: texture = a + b x texel: a (8 bits over [0, 2)), b (8 bits over [0, 1]), texels per metre
#      along u and v (8 bits each, 1/8 texel steps).
N_REC = 4
LIT_MAX = 2.0

# per material: texture a, b, layer, texels per metre along u and v, reflection, wetness factor
_MAT = np.zeros((_N_MATERIALS, 7))
_MAT[:, 0] = 1.0  # untextured by default
_MAT[_ASPHALT] = (0.86, 0.22, LAYER_GRAIN, 16.0, 16.0, 0.0, 1.0)
_MAT[_PAINT] = (0.92, 0.10, LAYER_GRAIN, 5.0, 5.0, 0.0, 0.8)
_MAT[_CONCRETE] = (0.90, 0.14, LAYER_SLABS, SLAB / 2.0, SLAB / 2.0, 0.0, 0.7)  # 2 m slabs
_MAT[_CURB] = (0.90, 0.10, LAYER_GRAIN, 3.0, 3.0, 0.0, 0.5)
_MAT[_GRASS] = (0.62, 0.55, LAYER_GRAIN, 3.0, 3.0, 0.0, 0.4)
_MAT[_BARK] = (0.80, 0.30, LAYER_GRAIN, 6.0, 0.5, 0.0, 0.0)
_MAT[_LEAVES] = (0.60, 0.65, LAYER_GRAIN, 2.5, 2.5, 0.0, 0.0)
_MAT[_ROOF] = (0.85, 0.20, LAYER_GRAIN, 1.5, 1.5, 0.0, 0.0)
_MAT[_GLASS, 5] = 0.5
_MAT[_CAR_PAINT, 5] = 0.12
_MAT[_METAL, 5] = 0.05
for _s in range(_N_STYLES):  # storeys 3 m + 0.15 m per style, columns 2.4 m + 0.35 m per (style mod 3)
    _layer = LAYER_GLASS_FACADE if _s == 5 else LAYER_FACADE
    _MAT[_FACADE0 + _s] = (
        0.92,
        0.12,
        _layer,
        WINDOW_CELL / (2.4 + 0.35 * (_s % 3)),
        WINDOW_CELL / (3.0 + 0.15 * _s),
        0,
        0,
    )
WINDOW_SPEC = 0.55  #: reflection strength of a window
WINDOW_SILL_M = 1.2  #: no windows below this height (but on glass facades)


def face_records(color: np.ndarray, material: np.ndarray, normal: np.ndarray, light: Lighting,
                 out: np.ndarray | None = None) -> np.ndarray:  # fmt: skip
    """(F, N_REC) uint32 records of faces with base colour (F, 3) uint8, material (F,) uint8 and
    unit normal (F, 3) float32 under ``light`` (written into ``out`` if given)."""
    w = light.weather
    if out is None:
        out = np.empty((len(material), N_REC), np.uint32)
    sky = 0.5 * (_rgb(w.sky_zenith) + _rgb(w.sky_horizon))
    amb = w.ambient * (0.55 + 0.45 * sky / max(sky.max(), 1e-3))
    consts = np.concatenate([amb, light.sun_dir, _rgb(w.sun_color),
                             [w.sun_intensity * (1.0 - 0.5 * w.cloudiness), w.wetness]])  # fmt: skip
    _records_kernel(np.ascontiguousarray(color, np.uint8).reshape(-1, 3), np.ascontiguousarray(material, np.uint8),
                    np.ascontiguousarray(normal, np.float32).reshape(-1, 3), _MAT, consts, out)  # fmt: skip
    return out


@njit(cache=True, inline="always")
def _q(v, lo, hi, bits):
    """v quantised to ``bits`` bits over [lo, hi] (clamped)."""
    top = (1 << bits) - 1
    return np.uint32(min(top, max(0, int((v - lo) / (hi - lo) * top + 0.5))))


@njit(cache=True)
def _records_kernel(color, material, normal, mat_table, c, out):
    """Face records (see ``face_records``); c = ambient RGB, sun direction, sun RGB, sun strength, wetness."""
    for f in range(material.shape[0]):
        mat = material[f]
        m = mat_table[mat]
        nx, ny, nz = float(normal[f, 0]), float(normal[f, 1]), float(normal[f, 2])
        # ambient tinted by the sky, brighter on upward faces; Lambert sun
        diff = c[9] * max(0.0, nx * c[3] + ny * c[4] + nz * c[5])
        hemi = 0.8 + 0.2 * nz
        lr, lg, lb = c[0] * hemi + diff * c[6], c[1] * hemi + diff * c[7], c[2] * hemi + diff * c[8]
        br, bg, bb = color[f, 0] / 255.0, color[f, 1] / 255.0, color[f, 2] / 255.0
        # wet ground: darker, lower contrast, and a mirror of the sky
        k = c[10] * m[6] if nz > 0.7 else 0.0
        mean = (br + bg + bb) / 3.0
        br = (br + (mean - br) * 0.3 * k) * (1.0 - 0.45 * k)
        bg = (bg + (mean - bg) * 0.3 * k) * (1.0 - 0.45 * k)
        bb = (bb + (mean - bb) * 0.3 * k) * (1.0 - 0.45 * k)
        spec = max(m[5], 0.85 * k)
        if mat == _LAMP:  # emissive
            lr = lg = lb = 1.1
            spec = 0.0
        layer, su, sv = int(m[2]), m[3], m[4]
        if mat >= _FACADE0 and nz * nz >= 0.25:  # a facade's sloped or flat faces: plain grain
            layer, su, sv = LAYER_GRAIN, 2.0, 2.0
        out[f, 0] = _q(br * lr, 0.0, LIT_MAX, 10) | (_q(bg * lg, 0.0, LIT_MAX, 10) << 10) \
            | (_q(bb * lb, 0.0, LIT_MAX, 10) << 20) | (np.uint32(layer) << 30)  # fmt: skip
        out[f, 1] = _q(lr, 0.0, LIT_MAX, 8) | (_q(lg, 0.0, LIT_MAX, 8) << 8) | (_q(lb, 0.0, LIT_MAX, 8) << 16) \
            | (_q(spec, 0.0, 1.0, 8) << 24)  # fmt: skip
        glass = np.uint32(1 if layer == LAYER_GLASS_FACADE else 0)
        out[f, 2] = _q(nx, -1.0, 1.0, 10) | (_q(ny, -1.0, 1.0, 10) << 10) | (_q(nz, -1.0, 1.0, 10) << 20) \
            | (glass << 30)  # fmt: skip
        out[f, 3] = _q(m[0], 0.0, 2.0, 8) | (_q(m[1], 0.0, 1.0, 8) << 8) | (_q(su, 0.0, 255.0 / 8.0, 8) << 16) \
            | (_q(sv, 0.0, 255.0 / 8.0, 8) << 24)  # fmt: skip


def set_lamp_records(rec: np.ndarray, lamp_faces: np.ndarray, lamp_of_face: np.ndarray, lamp_rgb: np.ndarray) -> None:
    """Write this frame's lamp colours (lamp_rgb (N, 3) uint8) into the records of the lamp faces
    (emissive: lit = colour x 1.1), keeping their layer bits."""
    if len(lamp_faces):
        rgb = np.asarray(lamp_rgb, np.float64).reshape(-1, 3)[lamp_of_face[lamp_faces]] / 255.0 * 1.1
        q = np.clip(np.round(rgb / LIT_MAX * 1023.0), 0, 1023).astype(np.uint32)
        rec[lamp_faces, 0] = (rec[lamp_faces, 0] & np.uint32(0xC0000000)) | q[:, 0] | (q[:, 1] << 10) | (q[:, 2] << 20)


# ------------------------------------------------------------------------------------- kernel

_F = np.float32
_LIT10 = _F(LIT_MAX / 1023.0)
_LIT8 = _F(LIT_MAX / 255.0)
_N10 = _F(2.0 / 1023.0)
_U8 = _F(1.0 / 255.0)
_A8 = _F(2.0 / 255.0)
_S8 = _F(1.0 / 8.0)
_ATLAS_SCALE = _F(1.0 / ATLAS_STEPS)
_CLOUD_SCALE = _F(1.6 * CLOUD_TEXELS_PER_UNIT)


@njit(cache=True, fastmath=True, inline="always")
def _pow64(c):
    """(c^8, c^64)."""
    c2 = c * c
    c8 = c2 * c2
    c8 = c8 * c8
    c64 = c8 * c8
    c64 = c64 * c64
    return c8, c64 * c64


@njit(cache=True, fastmath=True, inline="always")
def _sky_rgb(dx, dy, dz, p):
    """Sky colour (r, g, b) of a unit direction without clouds (gradient by the square root of its
    height, haze below the horizon, the sun's glow), the horizon-fog blend, and cos(angle to sun)."""
    up = max(dz, _F(0.0))
    t = math.sqrt(up)
    r = p[15] + (p[12] - p[15]) * t
    g = p[16] + (p[13] - p[16]) * t
    b = p[17] + (p[14] - p[17]) * t
    k = min(_F(1.0), max(-dz, _F(0.0)) * _F(4.0))
    r += (p[6] * _F(0.8) - r) * k
    g += (p[7] * _F(0.8) - g) * k
    b += (p[8] * _F(0.8) - b) * k
    cs = dx * p[3] + dy * p[4] + dz * p[5]
    c8, c64 = _pow64(max(cs, _F(0.0)))
    glow = (c8 * _F(0.25) + c64 * _F(0.45)) * p[18]
    fog = p[24] * (_F(1.0) - min(_F(1.0), up * _F(3.0)))
    return r + p[0] * glow, g + p[1] * glow, b + p[2] * glow, fog, cs


@njit(cache=True, fastmath=True, error_model="numpy", parallel=True)
def _shade_kernel(fidx, depth, rec, atlas, clouds, cam_rot, cam_pos, fx, fy, cx, cy, p, out):  # fmt: skip
    """fidx / depth (H, W) from the rasterizer (fidx indexes ``rec``; -1: sky); cam_rot (3, 3)
    float32 camera -> world rotation, cam_pos (3,) float32 (relative to nothing: world metres);
    p (_N_PARAMS,) float32. out (3, H, W) uint8 planes.

    The row loop is branch-free (a pixel computes both its surface and the sky, then selects), so
    that LLVM vectorises it; ``prange`` over rows is what marks the arrays as not aliasing."""
    height, width = fidx.shape
    tmask = atlas.shape[1] - 1
    cmask = clouds.shape[0] - 1
    fr, fg, fb = p[6], p[7], p[8]
    sx, sy, sz = p[3], p[4], p[5]
    spec_k = p[19] * _F(1.5)
    lo = p[20]
    cloud_on = p[21] * _F(0.9)
    disc = p[22] > _F(0.5)
    fog_k = -p[23] * _F(1.0 / 256.0)
    zero, one = _F(0.0), _F(1.0)
    for y in prange(height):
        ry = (_F(y) + _F(0.5) - cy) / fy
        bx = cam_rot[0, 1] * ry + cam_rot[0, 2]
        by = cam_rot[1, 1] * ry + cam_rot[1, 2]
        bz = cam_rot[2, 1] * ry + cam_rot[2, 2]
        for x in range(width):
            rx = (_F(x) + _F(0.5) - cx) / fx
            wx = cam_rot[0, 0] * rx + bx
            wy = cam_rot[1, 0] * rx + by
            wz = cam_rot[2, 0] * rx + bz
            inv = one / math.sqrt(wx * wx + wy * wy + wz * wz)
            dx, dy, dz = wx * inv, wy * inv, wz * inv
            f = fidx[y, x]
            is_sky = f < 0
            fi = max(f, 0)
            dep = depth[y, x]
            z = one if is_sky else dep
            px = cam_pos[0] + wx * z
            py = cam_pos[1] + wy * z
            pz = cam_pos[2] + wz * z
            w0, w1, w2, w3 = rec[fi, 0], rec[fi, 1], rec[fi, 2], rec[fi, 3]
            # ---- the surface: normal, texture axes in its plane, one texel
            nx = _F(w2 & 1023) * _N10 - one
            ny = _F((w2 >> 10) & 1023) * _N10 - one
            nz = _F((w2 >> 20) & 1023) * _N10 - one
            hn2 = nx * nx + ny * ny
            flat = hn2 < _F(1e-6)
            ih = one / math.sqrt(max(hn2, _F(1e-12)))
            tx = one if flat else ny * ih
            ty = zero if flat else -nx * ih
            su = _F((w3 >> 16) & 255) * _S8
            sv = _F(w3 >> 24) * _S8
            u = (px * tx + py * ty) * su
            v = (px * (ty * nz) - py * (tx * nz) + pz * (tx * ny - ty * nx)) * sv
            layer = w0 >> 30
            tv = _F(atlas[layer, int(math.floor(u)) & tmask, int(math.floor(v)) & tmask]) * _ATLAS_SCALE - one
            win = (tv >= _F(WINDOW)) & ((pz > _F(WINDOW_SILL_M)) | (((w2 >> 30) & 1) == 1))
            tex = _F(w3 & 255) * _A8 + _F((w3 >> 8) & 255) * _U8 * tv
            wl = tv - _F(WINDOW)
            lr, lg, lb = _F(w1 & 255) * _LIT8, _F((w1 >> 8) & 255) * _LIT8, _F((w1 >> 16) & 255) * _LIT8
            r = (_F(0.16) + _F(0.08) * wl) * lr if win else _F(w0 & 1023) * _LIT10 * tex
            g = (_F(0.20) + _F(0.08) * wl) * lg if win else _F((w0 >> 10) & 1023) * _LIT10 * tex
            b = (_F(0.26) + _F(0.06) * wl) * lb if win else _F((w0 >> 20) & 1023) * _LIT10 * tex
            spec = _F(WINDOW_SPEC) if win else _F(w1 >> 24) * _U8
            # ---- its reflection of the sky (no clouds) at grazing angles, and the sun's highlight
            cos_v = -(dx * nx + dy * ny + dz * nz)
            sgn = one if cos_v >= zero else -one  # two-sided: the normal faces the viewer
            nx, ny, nz, cos_v = nx * sgn, ny * sgn, nz * sgn, cos_v * sgn
            om = one - cos_v
            om2 = om * om
            fres = _F(0.04) + _F(0.96) * om2 * om2 * om
            c2 = _F(2.0) * cos_v
            rdx, rdy, rdz = dx + c2 * nx, dy + c2 * ny, dz + c2 * nz
            sr, sg, sb, sfog, hl = _sky_rgb(rdx, rdy, abs(rdz), p)
            sr += (fr - sr) * sfog
            sg += (fg - sg) * sfog
            sb += (fb - sb) * sfog
            k = spec * min(one, fres * _F(2.5))
            r += (sr - r) * k
            g += (sg - g) * k
            b += (sb - b) * k
            hl = max(zero, rdx * sx + rdy * sy + rdz * sz)
            h8, h64 = _pow64(hl)
            gl = spec * spec_k * h64
            r += gl * p[0]
            g += gl * p[1]
            b += gl * p[2]
            # ---- fog by distance: exp(-density x distance) as (1 - x / 256) ^ 256
            t = max(zero, one + fog_k * min(z / inv, _F(4000.0)))
            t = t * t
            t = t * t
            t = t * t
            t = t * t
            t = t * t
            t = t * t
            t = t * t
            t = t * t
            r = r * t + fr * (one - t)
            g = g * t + fg * (one - t)
            b = b * t + fb * (one - t)
            # ---- the sky: gradient, sun glow and disc, clouds on a plane 1 km up, the horizon in fog
            kr, kg, kb, kfog, cs = _sky_rgb(dx, dy, dz, p)
            sun_disc = disc & (cs > _F(0.99993))
            kr = one if sun_disc else kr
            kg = _F(0.97) if sun_disc else kg
            kb = _F(0.9) if sun_disc else kb
            dzc = max(dz, _F(0.01))
            cu = int(math.floor(dx / dzc * _CLOUD_SCALE)) & cmask
            cv = int(math.floor(dy / dzc * _CLOUD_SCALE)) & cmask
            c = min(one, max(zero, (clouds[cu, cv] - lo) * _F(1.0 / 0.3)))
            c *= min(one, max(zero, dz * _F(6.0))) * (cloud_on if dz > _F(0.01) else zero)
            kr += (p[9] - kr) * c
            kg += (p[10] - kg) * c
            kb += (p[11] - kb) * c
            kr += (fr - kr) * kfog
            kg += (fg - kg) * kfog
            kb += (fb - kb) * kfog
            r = kr if is_sky else r
            g = kg if is_sky else g
            b = kb if is_sky else b
            out[0, y, x] = np.uint8(min(_F(255.0), max(zero, r * _F(255.0) + _F(0.5))))
            out[1, y, x] = np.uint8(min(_F(255.0), max(zero, g * _F(255.0) + _F(0.5))))
            out[2, y, x] = np.uint8(min(_F(255.0), max(zero, b * _F(255.0) + _F(0.5))))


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


def shade(fidx: np.ndarray, depth: np.ndarray, records: np.ndarray, camera_to_world: np.ndarray, K: np.ndarray,
          lighting: Lighting, out: np.ndarray | None = None) -> np.ndarray:  # fmt: skip
    """RGB image ``(H, W, 3) uint8`` of one camera.

    Args:
        fidx, depth: ``(H, W)`` int32 face index (a row of ``records``; -1: sky) / float32 depth
            from the rasterizer.
        records: ``(F, N_REC)`` uint32 face records (``face_records``) under ``lighting``.
        camera_to_world: ``(4, 4)``; K ``(3, 3)``.
        out: an ``(H, W, 3)`` uint8 array to write into (a new one if None).
    """
    global _CACHED_FIRST
    h, w = fidx.shape
    planes = np.empty((3, h, w), dtype=np.uint8)
    rot = np.ascontiguousarray(camera_to_world[:3, :3], dtype=np.float32)
    pos = np.ascontiguousarray(camera_to_world[:3, 3], dtype=np.float32)
    args = (fidx, depth, records, texture_atlas(), cloud_tile(), rot, pos, np.float32(K[0, 0]), np.float32(K[1, 1]),
            np.float32(K[0, 2]), np.float32(K[1, 2]), lighting.params, planes)  # fmt: skip
    if not _CACHED_FIRST:  # run the cached build, as every other process does (``render.jit``)
        cached_first(_shade_kernel, args, "from sumodrive.render.shading import warm_up; warm_up()")
        _CACHED_FIRST = True
    _shade_kernel(*args)
    return cv2.merge((planes[0], planes[1], planes[2]), dst=out)


_CACHED_FIRST = False


def warm_up() -> None:
    """Compile (and cache) the shading kernel for the argument types ``shade`` passes it."""
    from sumodrive.harness.core.config import get_weather

    fidx = np.zeros((2, 2), np.int32)
    records = np.zeros((1, N_REC), np.uint32)
    shade(
        fidx,
        np.ones((2, 2), np.float32),
        records,
        np.eye(4),
        np.eye(3),
        lighting_from_weather(get_weather("ClearNoon")),
    )

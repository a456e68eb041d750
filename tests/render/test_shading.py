"""Shading: the vectorised kernel against a plain numpy reading of the same model, the face records
(light, wet ground, lamps, normals), and the baked tiles (periodic, windows only on facades)."""

from __future__ import annotations

import numpy as np
import pytest

from sumodrive.harness.core.config import get_weather
from sumodrive.harness.core.types import default_rig
from sumodrive.render import shading as S
from sumodrive.render.actors import build_actors, lamp_colors
from sumodrive.render.camera import intrinsics, world_to_camera


def _sky(d, p):
    """Sky (N, 3) without clouds, horizon-fog blend (N,) and cos(angle to the sun) (N,) of unit rays d (N, 3)."""
    up = np.maximum(d[:, 2], 0.0)
    t = np.sqrt(up)[:, None]
    c = p[15:18] + (p[12:15] - p[15:18]) * t
    k = np.minimum(1.0, np.maximum(-d[:, 2], 0.0) * 4.0)[:, None]
    c = c + (p[6:9] * 0.8 - c) * k
    cs = d @ p[3:6]
    cp = np.maximum(cs, 0.0)
    glow = (cp**8 * 0.25 + cp**64 * 0.45) * p[18]
    return c + p[0:3] * glow[:, None], p[24] * (1.0 - np.minimum(1.0, up * 3.0)), cs


def reference_shade(fidx, depth, rec, c2w, K, light):
    """The shading model of ``render.shading`` written out with numpy in float64: (H, W, 3) uint8."""
    p = light.params.astype(np.float64)
    h, w = fidx.shape
    xs, ys = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    ray = np.stack([(xs - K[0, 2]) / K[0, 0], (ys - K[1, 2]) / K[1, 1], np.ones_like(xs)], -1).reshape(-1, 3)
    wd = ray @ c2w[:3, :3].T
    d = wd / np.linalg.norm(wd, axis=1, keepdims=True)
    f = fidx.ravel()
    sky = f < 0
    z = np.where(sky, 1.0, depth.ravel())
    pos = c2w[:3, 3] + wd * z[:, None]
    w0, w1, w2, w3 = (rec[np.maximum(f, 0), i].astype(np.int64) for i in range(4))
    n = np.stack([(w2 >> s) & 1023 for s in (0, 10, 20)], -1) * (2.0 / 1023.0) - 1.0
    lit = np.stack([(w0 >> s) & 1023 for s in (0, 10, 20)], -1) * (S.LIT_MAX / 1023.0)
    light_on = np.stack([(w1 >> s) & 255 for s in (0, 8, 16)], -1) * (S.LIT_MAX / 255.0)
    # texture axes in the face's plane
    hn = np.hypot(n[:, 0], n[:, 1])
    flat = hn**2 < 1e-6
    t1 = np.where(
        flat[:, None], [1.0, 0.0, 0.0], np.stack([n[:, 1], -n[:, 0], 0 * hn], -1) / np.maximum(hn, 1e-6)[:, None]
    )
    t2 = np.cross(t1, n)
    u = (pos * t1).sum(1) * (((w3 >> 16) & 255) / 8.0)
    v = (pos * t2).sum(1) * ((w3 >> 24) / 8.0)
    atlas = S.texture_atlas()
    tv = atlas[w0 >> 30, np.floor(u).astype(np.int64) & (S.TILE - 1), np.floor(v).astype(np.int64) & (S.TILE - 1)]
    tv = tv / S.ATLAS_STEPS - 1.0
    win = (tv >= S.WINDOW) & ((pos[:, 2] > S.WINDOW_SILL_M) | (((w2 >> 30) & 1) == 1))
    tex = (w3 & 255) * (2.0 / 255.0) + ((w3 >> 8) & 255) / 255.0 * tv
    wl = tv - S.WINDOW
    win_rgb = np.stack([0.16 + 0.08 * wl, 0.20 + 0.08 * wl, 0.26 + 0.06 * wl], -1) * light_on
    c = np.where(win[:, None], win_rgb, lit * tex[:, None])
    spec = np.where(win, S.WINDOW_SPEC, (w1 >> 24) / 255.0)
    cos_v = -(d * n).sum(1)
    sgn = np.where(cos_v >= 0.0, 1.0, -1.0)
    n, cos_v = n * sgn[:, None], cos_v * sgn
    fres = 0.04 + 0.96 * (1.0 - cos_v) ** 5
    rd = d + 2.0 * cos_v[:, None] * n
    s_rgb, s_fog, _ = _sky(rd * [1.0, 1.0, 0.0] + np.abs(rd) * [0.0, 0.0, 1.0], p)
    s_rgb = s_rgb + (p[6:9] - s_rgb) * s_fog[:, None]
    k = spec * np.minimum(1.0, fres * 2.5)
    c = c + (s_rgb - c) * k[:, None]
    hl = np.maximum(0.0, rd @ p[3:6])
    c = c + (spec * p[19] * 1.5 * hl**64)[:, None] * p[0:3]
    dist = z * np.linalg.norm(wd, axis=1)
    t = np.maximum(0.0, 1.0 - p[23] / 256.0 * np.minimum(dist, 4000.0)) ** 256
    c = c * t[:, None] + p[6:9] * (1.0 - t[:, None])
    # the sky
    k_rgb, k_fog, cs = _sky(d, p)
    disc = (p[22] > 0.5) & (cs > 0.99993)
    k_rgb = np.where(disc[:, None], [1.0, 0.97, 0.9], k_rgb)
    dzc = np.maximum(d[:, 2], 0.01)
    scale = 1.6 * S.CLOUD_TEXELS_PER_UNIT
    clouds = S.cloud_tile()
    cu = np.floor(d[:, 0] / dzc * scale).astype(np.int64) & (S.CLOUD_TILE - 1)
    cv = np.floor(d[:, 1] / dzc * scale).astype(np.int64) & (S.CLOUD_TILE - 1)
    cl = np.clip((clouds[cu, cv] - p[20]) / 0.3, 0.0, 1.0)
    cl = cl * np.clip(d[:, 2] * 6.0, 0.0, 1.0) * np.where(d[:, 2] > 0.01, p[21] * 0.9, 0.0)
    k_rgb = k_rgb + (p[9:12] - k_rgb) * cl[:, None]
    k_rgb = k_rgb + (p[6:9] - k_rgb) * k_fog[:, None]
    c = np.where(sky[:, None], k_rgb, c)
    return np.clip(c * 255.0 + 0.5, 0.0, 255.0).astype(np.uint8).reshape(h, w, 3)


@pytest.mark.parametrize("weather", ["WetNoon", "ClearSunset", "HardRainNoon"])
def test_kernel_matches_the_numpy_reference(real_frame, weather):
    r, snap, pose = real_frame
    light = S.lighting_from_weather(get_weather(weather))
    actors = build_actors(snap)
    rec = r.face_records(light, actors, lamp_colors(r.scene, snap))
    seen = set()
    for spec in default_rig():
        w2c, K = world_to_camera(pose, spec), intrinsics(spec)
        depth, fidx = r.rasterize_view(actors, spec, w2c, K)
        c2w = np.linalg.inv(w2c)
        ours = S.shade(fidx, depth, rec, c2w, K, light).astype(int)
        ref = reference_shade(fidx, depth, rec, c2w, K, light).astype(int)
        diff = np.abs(ours - ref).max(axis=2)
        # float32 against float64: the odd texel or cloud cell on a boundary flips; the rest within 1
        assert np.mean(diff <= 1) > 0.995, (spec.name, np.mean(diff <= 1))
        assert np.mean(diff) < 0.05
        seen |= set(np.unique(np.sign(fidx)).tolist())
    assert seen == {-1, 0, 1} or {-1, 1} <= seen  # the frame has both sky and surfaces


def _face(material, normal=(0.0, 0.0, 1.0), color=(100, 100, 100)):
    return np.array([color], np.uint8), np.array([material], np.uint8), np.array([normal], np.float32)


def _lit(rec):
    return np.array([(int(rec[0, 0]) >> s) & 1023 for s in (0, 10, 20)]) * (S.LIT_MAX / 1023.0)


def test_face_records_light_wet_ground_and_normals():
    dry, wet = S.lighting_from_weather(get_weather("ClearNoon")), S.lighting_from_weather(get_weather("WetNoon"))
    road = _face(S._ASPHALT)
    rd, rw = S.face_records(*road, dry), S.face_records(*road, wet)
    assert _lit(rw).mean() < _lit(rd).mean()  # wet asphalt is darker ...
    assert (int(rw[0, 1]) >> 24) > 150 and (int(rd[0, 1]) >> 24) == 0  # ... and mirrors the sky
    wall = _face(S._ASPHALT, normal=(1.0, 0.0, 0.0))
    assert int(S.face_records(*wall, wet)[0, 1]) >> 24 == 0  # only ground faces get wet
    # the sun lights a face turned to it more than one turned away
    sun = dry.sun_dir
    towards = S.face_records(*_face(S._CONCRETE, normal=sun), dry)
    away = S.face_records(*_face(S._CONCRETE, normal=-sun), dry)
    assert _lit(towards).mean() > _lit(away).mean() + 0.1
    # normals survive their 10-bit packing
    n = np.array([0.6, -0.48, 0.64], np.float32)
    w2 = int(S.face_records(*_face(S._METAL, normal=n), dry)[0, 2])
    back = np.array([(w2 >> s) & 1023 for s in (0, 10, 20)]) * (2.0 / 1023.0) - 1.0
    np.testing.assert_allclose(back, n, atol=1.0 / 1023.0 + 1e-6)


def test_lamp_records_take_the_frame_colours():
    light = S.lighting_from_weather(get_weather("ClearNoon"))
    rec = S.face_records(np.array([[40, 40, 40]] * 2, np.uint8), np.array([S._LAMP, S._LAMP], np.uint8),
                         np.array([[0.0, -1.0, 0.0]] * 2, np.float32), light)  # fmt: skip
    layer = int(rec[0, 0]) >> 30
    S.set_lamp_records(rec, np.array([1]), np.array([-1, 0]), np.array([[255, 0, 0]], np.uint8))
    np.testing.assert_allclose(_lit(rec[1:]), [1.1, 0.0, 0.0], atol=S.LIT_MAX / 1023.0)
    np.testing.assert_allclose(_lit(rec[:1]), 0.157 * 1.1, atol=0.01)  # the other lamp keeps its own colour
    assert int(rec[1, 0]) >> 30 == layer


def test_tiles_are_periodic_and_windows_only_on_facades():
    noise = S.periodic_value_noise(64, 8, 3)
    # across the wrap the noise moves by no more than between any two neighbours inside
    inside = np.abs(np.diff(noise, axis=0)).max()
    assert np.abs(noise[0] - noise[-1]).max() <= inside + 1e-12
    atlas = S.texture_atlas().astype(float) / S.ATLAS_STEPS - 1.0
    for layer in (S.LAYER_GRAIN, S.LAYER_SLABS):
        assert atlas[layer].max() < S.WINDOW
    assert (atlas[S.LAYER_SLABS] < -0.5).mean() > 0.03  # joint lines
    for layer in (S.LAYER_FACADE, S.LAYER_GLASS_FACADE):
        share = (atlas[layer] >= S.WINDOW).mean()
        assert 0.2 < share < 0.95
    assert (atlas[S.LAYER_GLASS_FACADE] >= S.WINDOW).mean() > (atlas[S.LAYER_FACADE] >= S.WINDOW).mean()
    clouds = S.cloud_tile()
    assert clouds.shape == (S.CLOUD_TILE, S.CLOUD_TILE) and 0.0 <= clouds.min() and clouds.max() < 1.0

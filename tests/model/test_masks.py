"""Tests for model/masks.py: saliency mask M, noisy mask f(M), attention target."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from sumodrive.model import masks as mm
from sumodrive.render import labels as lb

SALIENT = (lb.VEHICLE, lb.PEDESTRIAN, lb.TRAFFIC_LIGHT, lb.TRAFFIC_SIGN, lb.ROAD_LINE)
NOT_SALIENT = (lb.BUILDING, lb.SKY, lb.ROAD, lb.VEGETATION, lb.TERRAIN, lb.POLE)


def bands(classes: tuple[int, ...], height: int = 6, width: int = 3) -> np.ndarray:
    """(height, len(classes) * width) uint8 segmentation: one vertical band per class."""
    return np.repeat(np.asarray(classes, dtype=np.uint8), width)[None, :].repeat(height, axis=0)


def full(shape: tuple[int, int], value: float) -> np.ndarray:
    return np.full(shape, value, dtype=np.float32)


# ---------------------------------------------------------------- saliency mask M


def test_max_depth_for_town():
    assert mm.max_depth_for_town(multi_lane=False) == 20.0
    assert mm.max_depth_for_town(multi_lane=True) == 40.0


def test_salient_classes_in_mask_and_others_not():
    seg = bands(SALIENT + NOT_SALIENT)
    mask = mm.saliency_mask(seg, full(seg.shape, 5.0))
    assert mask.dtype == bool and mask.shape == seg.shape
    for k, label in enumerate(SALIENT + NOT_SALIENT):
        column = mask[:, 3 * k : 3 * k + 3]
        if label in SALIENT:
            assert column.all(), label
        else:
            assert not column.any(), label


def test_depth_threshold_drops_far_pixels():
    seg = np.full((1, 4), lb.VEHICLE, dtype=np.uint8)
    depth = np.array([[5.0, 19.9, 20.0, 25.0]], dtype=np.float32)
    assert mm.saliency_mask(seg, depth).tolist() == [[True, True, False, False]]
    assert mm.saliency_mask(seg, depth, max_depth_m=40.0).tolist() == [[True] * 4]
    sky = np.full((1, 1), lb.SKY, dtype=np.uint8)
    assert not mm.saliency_mask(sky, full((1, 1), 1000.0), max_depth_m=40.0).any()


def test_road_border_is_sidewalk_band_next_to_road():
    seg = np.full((8, 20), lb.SIDEWALK, dtype=np.uint8)
    seg[:, :8] = lb.ROAD
    mask = mm.saliency_mask(seg, full(seg.shape, 5.0), border_px=3)
    expected = np.zeros_like(mask)
    expected[:, 8:11] = True  # sidewalk columns 8, 9, 10 lie within 3 px of road column 7
    np.testing.assert_array_equal(mask, expected)
    # border_px = 0: no road borders at all
    assert not mm.saliency_mask(seg, full(seg.shape, 5.0), border_px=0).any()


def test_road_border_from_road_line_and_not_far_from_road():
    seg = np.full((9, 9), lb.SIDEWALK, dtype=np.uint8)
    seg[4, 4] = lb.ROAD_LINE  # a lone lane-marking pixel in the middle of a sidewalk
    mask = mm.saliency_mask(seg, full(seg.shape, 5.0), border_px=2)
    expected = np.zeros((9, 9), dtype=bool)
    expected[2:7, 2:7] = True  # Chebyshev distance <= 2, the marking itself included
    np.testing.assert_array_equal(mask, expected)
    # a sidewalk with no road anywhere has no border
    only_sidewalk = np.full((9, 9), lb.SIDEWALK, dtype=np.uint8)
    assert not mm.saliency_mask(only_sidewalk, full((9, 9), 5.0)).any()


def test_road_border_beyond_depth_threshold_dropped():
    seg = np.full((4, 6), lb.SIDEWALK, dtype=np.uint8)
    seg[:, :3] = lb.ROAD
    depth = full(seg.shape, 5.0)
    depth[2:] = 30.0
    mask = mm.saliency_mask(seg, depth, border_px=1)
    expected = np.zeros_like(mask)
    expected[:2, 3] = True
    np.testing.assert_array_equal(mask, expected)


def test_saliency_masks_batch_equals_per_camera():
    rng = np.random.default_rng(0)
    seg = rng.integers(0, 23, size=(3, 16, 12)).astype(np.uint8)
    depth = rng.uniform(0.0, 50.0, size=(3, 16, 12)).astype(np.float32)
    batch = mm.saliency_masks(seg, depth, max_depth_m=40.0)
    for k in range(3):
        np.testing.assert_array_equal(batch[k], mm.saliency_mask(seg[k], depth[k], 40.0))
    with pytest.raises(ValueError):
        mm.saliency_masks(seg[0], depth[0])
    with pytest.raises(ValueError):
        mm.saliency_mask(seg, depth[:2])


def test_dilate_matches_slow_reference():
    rng = np.random.default_rng(1)
    mask = rng.random((2, 13, 11)) < 0.05
    for radius in (0, 1, 3):
        slow = np.zeros_like(mask)
        for k, y, x in np.argwhere(mask):
            slow[k, max(y - radius, 0) : y + radius + 1, max(x - radius, 0) : x + radius + 1] = True
        np.testing.assert_array_equal(mm.dilate(mask, radius), slow)


# ---------------------------------------------------------------- Perlin noise


def test_gradient_noise_is_zero_at_lattice_points_and_linear_nearby():
    rng = np.random.default_rng(2)
    angle = rng.uniform(0, 2 * np.pi, size=(5, 5))
    gy, gx = np.sin(angle), np.cos(angle)
    y = np.arange(4.0)[:, None]
    x = np.arange(4.0)[None, :]
    np.testing.assert_allclose(mm._gradient_noise(y, x, gy, gx), 0.0, atol=1e-12)
    # just off a lattice point the noise is the dot product with that point's gradient
    eps = 1e-4
    value = mm._gradient_noise(np.array([[1.0 + eps]]), np.array([[2.0]]), gy, gx)
    assert value[0, 0] == pytest.approx(gy[1, 2] * eps, rel=1e-3)


def test_perlin_noise_range_and_determinism():
    a = mm.perlin_noise((40, 50), 8.0, np.random.default_rng(3))
    b = mm.perlin_noise((40, 50), 8.0, np.random.default_rng(3))
    c = mm.perlin_noise((40, 50), 8.0, np.random.default_rng(4))
    assert a.shape == (40, 50) and a.dtype == np.float32
    assert a.min() >= -1.0 and a.max() <= 1.0 and a.std() > 0.1
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    with pytest.raises(ValueError):
        mm.perlin_noise((4, 4), 0.0, np.random.default_rng(0))


def test_depth_scaled_noise_gives_near_regions_larger_blobs():
    depth = full((128, 128), 100.0)
    depth[:, :64] = 2.0  # near half: period 64 px; far half: period 4 px
    noise = mm.depth_scaled_noise(depth, np.random.default_rng(5))
    step = np.abs(np.diff(noise, axis=0))
    near, far = step[:, 4:60].mean(), step[:, 68:124].mean()
    assert near * 4 < far  # ~16x smoother in theory
    np.testing.assert_array_equal(mm.blob_period_px(np.array([2.0, 10.0, 100.0]), 200.0, 4.0, 64.0), [64.0, 20.0, 4.0])


# ---------------------------------------------------------------- granular holes


def test_granular_drop_probability_bins():
    depth = np.array([0.5, 9.99, 10.0, 19.99, 20.0, 1000.0])
    np.testing.assert_array_equal(mm.granular_drop_probability(depth), [0.7, 0.7, 0.5, 0.5, 0.1, 0.1])


def test_granular_hole_density_falls_with_depth():
    seg = np.full((200, 384), lb.VEHICLE, dtype=np.uint8)
    depth = full(seg.shape, 5.0)
    depth[:, 128:256] = 15.0
    depth[:, 256:] = 30.0
    holes = mm.granular_holes(np.ones(seg.shape, bool), seg, depth, np.random.default_rng(6))
    near, mid, far = holes[:, :128].mean(), holes[:, 128:256].mean(), holes[:, 256:].mean()
    assert near == pytest.approx(0.7, abs=0.06)
    assert mid == pytest.approx(0.5, abs=0.06)
    assert far == pytest.approx(0.1, abs=0.05)
    assert near > mid > far


def test_granular_holes_are_whole_cells_at_uniform_depth():
    seg = np.full((64, 64), lb.TRAFFIC_SIGN, dtype=np.uint8)
    holes = mm.granular_holes(np.ones(seg.shape, bool), seg, full(seg.shape, 15.0), np.random.default_rng(7))
    assert 0 < holes.mean() < 1
    # some 4-px tiling offset makes every interior 4x4 block all-holed or all-kept
    found = False
    for oy in range(4):
        for ox in range(4):
            blocks = holes[oy : oy + 56, ox : ox + 56].reshape(14, 4, 14, 4).mean(axis=(1, 3))
            found |= bool(np.all((blocks == 0) | (blocks == 1)))
    assert found


def test_granular_holes_spare_lane_markings_other_classes_and_non_mask():
    seg = np.full((40, 40), lb.ROAD_LINE, dtype=np.uint8)
    seg[:, 20:] = lb.PEDESTRIAN
    mask = np.ones(seg.shape, bool)
    assert not mm.granular_holes(mask, seg, full(seg.shape, 2.0), np.random.default_rng(8)).any()
    cars = np.full((40, 40), lb.VEHICLE, dtype=np.uint8)
    off = np.zeros(seg.shape, bool)  # vehicle pixels not in M are not holed either
    assert not mm.granular_holes(off, cars, full(seg.shape, 2.0), np.random.default_rng(8)).any()


# ---------------------------------------------------------------- noisy mask f(M)


def scene() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A 96x128 view: road, a near car (5 m), a far car (15 m), a lane marking, sky on top."""
    seg = np.full((96, 128), lb.ROAD, dtype=np.uint8)
    seg[:20] = lb.SKY
    seg[30:60, 10:60] = lb.VEHICLE
    seg[30:45, 80:110] = lb.VEHICLE
    seg[60:96, 62:65] = lb.ROAD_LINE
    depth = full(seg.shape, 8.0)
    depth[:20] = 1000.0
    depth[30:60, 10:60] = 5.0
    depth[30:45, 80:110] = 15.0
    return seg, depth, mm.saliency_mask(seg, depth)


def test_noisy_mask_range_determinism_and_seed_dependence():
    seg, depth, mask = scene()
    a = mm.noisy_mask(mask, seg, depth, seed=11)
    assert a.dtype == np.float32 and a.shape == mask.shape
    assert a.min() >= 0.0 and a.max() <= 1.0
    assert not np.array_equal(a, mask.astype(np.float32))
    np.testing.assert_array_equal(a, mm.noisy_mask(mask, seg, depth, seed=11))
    assert not np.array_equal(a, mm.noisy_mask(mask, seg, depth, seed=12))


def test_noisy_mask_guarantees():
    seg, depth, mask = scene()
    cfg = mm.NoiseConfig()
    for seed in range(5):
        f = mm.noisy_mask(mask, seg, depth, seed=seed, config=cfg)
        # lane markings are never dropped: every marking pixel keeps an intensity >= min
        lane = mask & (seg == lb.ROAD_LINE)
        assert lane.sum() == 36 * 3
        assert np.all(f[lane] >= cfg.min_intensity)
        # pixels of M are 0 or at least min_intensity
        inside = f[mask]
        assert np.all((inside == 0) | (inside >= cfg.min_intensity))
        # nothing appears far from M
        near_m = mm.dilate(mask, cfg.false_positive_radius_px)
        assert not f[~near_m].any()
        # intensity varies (blobs), it is not binary
        assert np.unique(f[mask & (f > 0)]).size > 10


def test_noisy_mask_holes_more_in_near_car_than_far_car():
    seg, depth, mask = scene()
    near_zero, far_zero = [], []
    for seed in range(4):
        f = mm.noisy_mask(mask, seg, depth, seed=seed)
        near_zero.append((f[32:58, 12:58] == 0).mean())
        far_zero.append((f[32:43, 82:108] == 0).mean())
    assert np.mean(near_zero) > 0.6  # ~0.7 granular plus some blob dropouts
    assert np.mean(near_zero) > np.mean(far_zero) + 0.1


def test_noisy_mask_without_granular_noise_keeps_most_of_a_car():
    seg, depth, mask = scene()
    cfg = mm.NoiseConfig(granular_drop_probs=(0.0, 0.0, 0.0))
    f = mm.noisy_mask(mask, seg, depth, seed=3, config=cfg)
    assert (f[30:60, 10:60] > 0).mean() > 0.75


def test_noise_config_validation():
    with pytest.raises(ValueError):
        mm.NoiseConfig(granular_drop_probs=(0.5, 0.1))
    with pytest.raises(ValueError):
        mm.NoiseConfig(granular_depth_edges_m=(20.0, 10.0))
    with pytest.raises(ValueError):
        mm.NoiseConfig(granular_drop_probs=(1.5, 0.5, 0.1))
    with pytest.raises(ValueError):
        mm.NoiseConfig(cell_px=0)


def test_frame_seed_deterministic_and_distinct():
    assert mm.frame_seed(1, 2, 3, 4) == mm.frame_seed(1, 2, 3, 4)
    assert mm.frame_seed(1, 2, 3, 4) != mm.frame_seed(1, 2, 4, 3)
    seeds = {mm.frame_seed(s, e, f, c) for s in range(3) for e in range(3) for f in range(20) for c in range(3)}
    assert len(seeds) == 3 * 3 * 20 * 3
    assert all(0 <= s < 2**63 for s in seeds)
    with pytest.raises(ValueError):
        mm.frame_seed(-1, 0, 0, 0)


# ---------------------------------------------------------------- attention target


def test_area_resize_divisible_block():
    mask = np.zeros((12, 12), bool)
    mask[4:6, 6:8] = True  # exactly grid cell (2, 3) of a 6x6 grid
    cells = mm.area_resize(mask, (6, 6))
    expected = np.zeros((6, 6))
    expected[2, 3] = 1.0
    np.testing.assert_allclose(cells, expected, atol=1e-12)


def test_area_resize_block_spanning_cells():
    mask = np.zeros((12, 12), bool)
    mask[1:5, 1:5] = True  # covers pixel rows/cols 1..4 -> cells 0 (1 px), 1 (2 px), 2 (1 px)
    cells = mm.area_resize(mask, (6, 6))
    expected = np.zeros((6, 6))
    expected[:3, :3] = np.outer([0.5, 1.0, 0.5], [0.5, 1.0, 0.5])
    np.testing.assert_allclose(cells, expected, atol=1e-12)


def test_area_resize_non_divisible():
    mask = np.zeros((5, 5), bool)
    mask[2, 2] = True  # the centre pixel is cut in half by both 2.5-px cell boundaries
    np.testing.assert_allclose(mm.area_resize(mask, (2, 2)), np.full((2, 2), 0.04), atol=1e-12)
    rng = np.random.default_rng(9)
    image = rng.random((3, 10, 13)).astype(np.float32)
    ours = mm.area_resize(image, (3, 4))
    theirs = np.stack([cv2.resize(x, (4, 3), interpolation=cv2.INTER_AREA) for x in image])
    np.testing.assert_allclose(ours, theirs, atol=1e-5)


def test_attention_target_token_order_camera_major():
    k, h, w = 3, 2, 3
    masks = np.zeros((k, 4, 6), bool)  # 2x2 pixels per token
    masks[1, 2:4, 0:2] = True  # camera 1, row 1, col 0
    target = mm.attention_target(masks, (h, w))
    assert target.shape == (k * h * w,) and target.dtype == np.float32
    expected = np.zeros(k * h * w)
    expected[1 * h * w + 1 * w + 0] = 1.0  # = 9 (concatenating along width would give 12)
    np.testing.assert_array_equal(target, expected)


def test_attention_target_weights_and_sum():
    masks = np.zeros((2, 4, 4), bool)
    masks[0, 0:2, 2:4] = True  # camera 0, cell (0, 1), full
    masks[1, 2:4, 0:2] = True  # camera 1, cell (1, 0), half full
    masks[1, 2, 0:2] = False
    target = mm.attention_target(masks, (2, 2))
    expected = np.zeros(8)
    expected[0 * 4 + 0 * 2 + 1] = 1.0 / 1.5
    expected[1 * 4 + 1 * 2 + 0] = 0.5 / 1.5
    np.testing.assert_allclose(target, expected, rtol=1e-6)
    assert target.sum() == pytest.approx(1.0)


def test_attention_target_all_zero_guard_and_batch():
    zeros = mm.attention_target(np.zeros((3, 6, 6)), (3, 3))
    assert zeros.shape == (27,) and not np.isnan(zeros).any() and not zeros.any()
    batch = np.zeros((2, 3, 6, 6), np.float32)
    batch[1, 2] = 0.5  # uniform soft mask on camera 2 of sample 1
    target = mm.attention_target(batch, (3, 3))
    assert target.shape == (2, 27)
    assert not target[0].any()
    np.testing.assert_allclose(target[1, 18:], 1.0 / 9.0, rtol=1e-6)
    assert not target[1, :18].any()
    with pytest.raises(ValueError):
        mm.attention_target(np.zeros((6, 6)), (3, 3))


def test_noisy_masks_per_camera_seeds():
    seg, depth, mask = scene()
    stack = mm.noisy_masks(np.stack([mask, mask]), np.stack([seg, seg]), np.stack([depth, depth]), [5, 6])
    np.testing.assert_array_equal(stack[0], mm.noisy_mask(mask, seg, depth, 5))
    np.testing.assert_array_equal(stack[1], mm.noisy_mask(mask, seg, depth, 6))
    with pytest.raises(ValueError):
        mm.noisy_masks(np.stack([mask, mask]), np.stack([seg, seg]), np.stack([depth, depth]), [5])

"""Saliency masks M, noisy masks f(M) and the attention-loss target.

Pure numpy (no torch): the collector, the dataset and the Soft/Hard-Mask baselines all call these.

* :func:`saliency_mask` builds the binary ground-truth mask M from the renderer's segmentation
  (CARLA 0.9.13 label IDs, :mod:`render.labels`) and depth (metres along the optical axis).
* :func:`noisy_mask` applies f, which makes M look like the output of a real segmentation model:
  depth-aware Perlin blobs of varying intensity, blob dropouts and false positives, and granular
  holes in large objects. The result is float32 in [0, 1].
* :func:`attention_target` resizes K camera masks to the token grid by exact area averaging and
  flattens them camera-major into the distribution the attention loss compares against.
* :func:`frame_seed` derives the per-frame seed of f from (episode seed, episode, frame, camera).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sumodrive.render.labels import (
    PEDESTRIAN,
    ROAD,
    ROAD_LINE,
    SIDEWALK,
    TRAFFIC_LIGHT,
    TRAFFIC_SIGN,
    VEHICLE,
)

#: Classes salient wherever they are nearer than the depth threshold. Road borders (sidewalk
#: pixels next to the road) are added separately by :func:`saliency_mask`.
DEFAULT_SALIENT: tuple[int, ...] = (VEHICLE, PEDESTRIAN, TRAFFIC_LIGHT, TRAFFIC_SIGN, ROAD_LINE)

#: Classes whose pixels count as "road" when looking for road borders.
ROAD_CLASSES: tuple[int, ...] = (ROAD, ROAD_LINE)

SINGLE_LANE_MAX_DEPTH_M = 20.0  # [m] saliency depth threshold in single-lane towns
MULTI_LANE_MAX_DEPTH_M = 40.0  # [m] saliency depth threshold in multi-lane towns


def max_depth_for_town(multi_lane: bool) -> float:
    """Saliency depth threshold [m]: 20 m in single-lane towns, 40 m in multi-lane towns."""
    return MULTI_LANE_MAX_DEPTH_M if multi_lane else SINGLE_LANE_MAX_DEPTH_M


# --------------------------------------------------------------------------------------------
# Saliency mask M
# --------------------------------------------------------------------------------------------


def dilate(mask: np.ndarray, radius_px: int) -> np.ndarray:
    """Binary dilation of ``mask (..., H, W)`` by a (2r+1)x(2r+1) square over the last two axes.

    A pixel is set when some set pixel lies within Chebyshev distance ``radius_px`` of it.
    Leading axes are batch axes. Returns a new bool array of the same shape.
    """
    if radius_px < 0:
        raise ValueError(f"radius_px must be >= 0, got {radius_px}")
    out = np.asarray(mask, dtype=bool).copy()
    if out.ndim < 2:
        raise ValueError(f"mask must have at least 2 dimensions, got shape {out.shape}")
    for axis in (-1, -2):  # the square is separable: a 1-D max along each axis
        src = out.copy()
        n = src.shape[axis]
        for s in range(1, min(radius_px, n - 1) + 1):
            lo = [slice(None)] * src.ndim
            hi = [slice(None)] * src.ndim
            lo[axis], hi[axis] = slice(0, n - s), slice(s, n)
            out[tuple(hi)] |= src[tuple(lo)]
            out[tuple(lo)] |= src[tuple(hi)]
    return out


def _check_seg_depth(seg: np.ndarray, depth: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    seg = np.asarray(seg)
    depth = np.asarray(depth)
    if seg.ndim < 2:
        raise ValueError(f"seg must be (..., H, W), got shape {seg.shape}")
    if seg.shape != depth.shape:
        raise ValueError(f"seg {seg.shape} and depth {depth.shape} must have the same shape")
    if not np.issubdtype(seg.dtype, np.integer):
        raise ValueError(f"seg must hold integer label IDs, got dtype {seg.dtype}")
    return seg, depth


def saliency_mask(
    seg: np.ndarray,
    depth: np.ndarray,
    max_depth_m: float = SINGLE_LANE_MAX_DEPTH_M,
    border_px: int = 3,
    classes: tuple[int, ...] = DEFAULT_SALIENT,
) -> np.ndarray:
    """The binary saliency mask M.

    Args:
        seg: (H, W) or (K, H, W) integer CARLA label IDs; leading axes are batch axes.
        depth: same shape, float metres along the optical axis (sky = 1000 m).
        max_depth_m: pixels at depth >= this are never salient (see :func:`max_depth_for_town`).
        border_px: road-border width; sidewalk pixels within this Chebyshev distance of a road or
            road-line pixel are salient. 0 turns road borders off.
        classes: label IDs salient on their own.

    Returns:
        bool array of ``seg``'s shape: True where salient.
    """
    seg, depth = _check_seg_depth(seg, depth)
    salient = np.isin(seg, np.asarray(classes, dtype=seg.dtype))
    if border_px > 0:
        road = np.isin(seg, np.asarray(ROAD_CLASSES, dtype=seg.dtype))
        salient |= dilate(road, border_px) & (seg == SIDEWALK)
    return salient & (depth < max_depth_m)


def saliency_masks(seg: np.ndarray, depth: np.ndarray, **options) -> np.ndarray:
    """:func:`saliency_mask` for a stack of cameras: seg, depth (K, H, W) -> (K, H, W) bool;
    ``options`` as for :func:`saliency_mask`."""
    if np.ndim(seg) != 3:
        raise ValueError(f"seg must be (K, H, W), got shape {np.shape(seg)}")
    return saliency_mask(seg, depth, **options)


# --------------------------------------------------------------------------------------------
# Perlin noise
# --------------------------------------------------------------------------------------------


def _fade(t: np.ndarray) -> np.ndarray:
    """Perlin's quintic fade 6t^5 - 15t^4 + 10t^3."""
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0)


def _gradient_noise(y: np.ndarray, x: np.ndarray, grad_y: np.ndarray, grad_x: np.ndarray) -> np.ndarray:
    """Raw 2-D Perlin noise at lattice coordinates.

    Args:
        y: (H, 1) and x: (1, W) non-negative coordinates in lattice units (broadcast together).
        grad_y, grad_x: (Gy, Gx) unit gradient components at the lattice points; the coordinates
            must satisfy floor(y) + 1 < Gy and floor(x) + 1 < Gx.

    Returns:
        (H, W) float64 noise in [-sqrt(1/2), sqrt(1/2)]; exactly 0 at integer coordinates.
    """
    y0 = np.floor(y).astype(np.intp)
    x0 = np.floor(x).astype(np.intp)
    fy = y - y0
    fx = x - x0

    rows, cols = y0.reshape(-1), x0.reshape(-1)

    def corner(dy: int, dx: int) -> np.ndarray:
        # rows then columns: two 1-D gathers instead of one broadcast 2-D fancy index (same values)
        gy = grad_y[rows + dy][:, cols + dx].reshape(np.broadcast_shapes(y.shape, x.shape))
        gx = grad_x[rows + dy][:, cols + dx].reshape(gy.shape)
        return gy * (fy - dy) + gx * (fx - dx)

    u = _fade(fx)
    v = _fade(fy)
    c00, c01, c10, c11 = corner(0, 0), corner(0, 1), corner(1, 0), corner(1, 1)
    top = c00 + u * (c01 - c00)
    bottom = c10 + u * (c11 - c10)
    return top + v * (bottom - top)


def perlin_noise(shape: tuple[int, int], period_px: float, rng: np.random.Generator) -> np.ndarray:
    """Seeded 2-D Perlin noise on an image grid.

    Args:
        shape: (H, W) of the output.
        period_px: lattice spacing in pixels (the typical blob diameter); must be > 0.
        rng: source of the random gradients and of a random sub-cell lattice offset.

    Returns:
        (H, W) float32 in [-1, 1] (raw Perlin scaled by sqrt 2), sampled at pixel centres.
    """
    if period_px <= 0:
        raise ValueError(f"period_px must be > 0, got {period_px}")
    h, w = shape
    gy = int(np.ceil(h / period_px)) + 2
    gx = int(np.ceil(w / period_px)) + 2
    angle = rng.uniform(0.0, 2.0 * np.pi, size=(gy, gx))
    off_y, off_x = rng.uniform(0.0, 1.0, size=2)
    y = ((np.arange(h) + 0.5) / period_px + off_y)[:, None]
    x = ((np.arange(w) + 0.5) / period_px + off_x)[None, :]
    noise = _gradient_noise(y, x, np.sin(angle), np.cos(angle)) * np.sqrt(2.0)
    return np.clip(noise, -1.0, 1.0).astype(np.float32)


def blob_period_px(
    depth_m: np.ndarray, blob_scale_px_m: float, min_period_px: float, max_period_px: float
) -> np.ndarray:
    """Wanted blob period [px] per pixel: ``blob_scale_px_m / depth``, clipped to the range.

    Nearer pixels get larger blobs, as an object's image shrinks like 1 / depth.
    """
    depth_m = np.maximum(np.asarray(depth_m, dtype=np.float64), 1e-6)
    return np.clip(blob_scale_px_m / depth_m, min_period_px, max_period_px)


def depth_scaled_noise(
    depth_m: np.ndarray,
    rng: np.random.Generator,
    blob_scale_px_m: float = 200.0,
    min_period_px: float = 4.0,
    max_period_px: float = 64.0,
) -> np.ndarray:
    """Perlin noise whose blob size follows depth: near regions get larger blobs.

    Octaves of period ``min_period_px * 2**k`` are generated over the whole image; each pixel
    blends the two octaves around its wanted period (:func:`blob_period_px`) linearly in
    log2(period), renormalised so the blend keeps the octaves' spread.

    Args:
        depth_m: (H, W) metres.
        rng: noise source.

    Returns:
        (H, W) float32 in [-1, 1].
    """
    depth_m = np.asarray(depth_m)
    if depth_m.ndim != 2:
        raise ValueError(f"depth_m must be (H, W), got shape {depth_m.shape}")
    if not 0 < min_period_px <= max_period_px:
        raise ValueError("need 0 < min_period_px <= max_period_px")
    n_octaves = int(np.ceil(np.log2(max_period_px / min_period_px))) + 1
    n_octaves = max(n_octaves, 2)
    octaves = np.stack(
        [perlin_noise(depth_m.shape, min_period_px * 2.0**k, rng) for k in range(n_octaves)]
    )  # (L, H, W)
    period = blob_period_px(depth_m, blob_scale_px_m, min_period_px, max_period_px)
    t = np.log2(period / min_period_px)
    lo = np.minimum(np.floor(t).astype(np.intp), n_octaves - 2)
    frac = np.clip(t - lo, 0.0, 1.0)
    a = np.take_along_axis(octaves, lo[None], axis=0)[0]
    b = np.take_along_axis(octaves, lo[None] + 1, axis=0)[0]
    blend = ((1.0 - frac) * a + frac * b) / np.sqrt((1.0 - frac) ** 2 + frac**2)
    return np.clip(blend, -1.0, 1.0).astype(np.float32)


# --------------------------------------------------------------------------------------------
# Noisy mask f(M)
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class NoiseConfig:
    """Parameters of the mask noise f.

    Perlin blobs (all noise fields are :func:`depth_scaled_noise`):
        blob_scale_px_m: blob period [px] times depth [m]; 200 gives 40 px blobs at 5 m.
        min_period_px, max_period_px: range of blob periods [px].
        intensity_mean, intensity_gain: salient intensity = mean + gain * noise, clipped to
            [min_intensity, 1].
        min_intensity: lowest intensity of a salient pixel that is not dropped.
        dropout_threshold: salient pixels (except ``thin_classes``) whose dropout noise is below
            this are set to 0 (blob-shaped false negatives).
        false_positive_threshold, false_positive_gain: non-salient pixels within
            ``false_positive_radius_px`` of M whose noise exceeds the threshold get
            ``gain * (noise - threshold)``, clipped to [0, 1] (blob-shaped false positives).
    Granular holes (:func:`granular_holes`):
        cell_px: side of the square cells dropped as a unit [px].
        granular_depth_edges_m: increasing depth bin edges [m].
        granular_drop_probs: drop probability of a cell in each depth bin
            (len(edges) + 1 values): <10 m, 10-20 m, >=20 m by default.
        granular_classes: labels that get holes (large objects).
    thin_classes: labels never dropped, neither by blobs nor by holes (lane markings).
    """

    blob_scale_px_m: float = 200.0
    min_period_px: float = 4.0
    max_period_px: float = 64.0
    intensity_mean: float = 0.75
    intensity_gain: float = 0.8
    min_intensity: float = 0.2
    dropout_threshold: float = -0.45
    false_positive_threshold: float = 0.45
    false_positive_gain: float = 2.5
    false_positive_radius_px: int = 6
    cell_px: int = 4
    granular_depth_edges_m: tuple[float, ...] = (10.0, 20.0)
    granular_drop_probs: tuple[float, ...] = (0.7, 0.5, 0.1)
    granular_classes: tuple[int, ...] = (VEHICLE, TRAFFIC_LIGHT, TRAFFIC_SIGN)
    thin_classes: tuple[int, ...] = (ROAD_LINE,)

    def __post_init__(self) -> None:
        if not 0 < self.min_period_px <= self.max_period_px:
            raise ValueError("need 0 < min_period_px <= max_period_px")
        if not 0.0 <= self.min_intensity <= 1.0:
            raise ValueError("min_intensity must be in [0, 1]")
        if self.cell_px < 1:
            raise ValueError("cell_px must be >= 1")
        if self.false_positive_radius_px < 0:
            raise ValueError("false_positive_radius_px must be >= 0")
        if len(self.granular_drop_probs) != len(self.granular_depth_edges_m) + 1:
            raise ValueError("granular_drop_probs needs one more entry than granular_depth_edges_m")
        if np.any(np.diff(self.granular_depth_edges_m) <= 0):
            raise ValueError("granular_depth_edges_m must be strictly increasing")
        if not all(0.0 <= p <= 1.0 for p in self.granular_drop_probs):
            raise ValueError("granular_drop_probs must lie in [0, 1]")


def granular_drop_probability(depth_m: np.ndarray, config: NoiseConfig = NoiseConfig()) -> np.ndarray:
    """Drop probability of a granular cell at each depth: (...) metres -> (...) float64.

    With the defaults: 0.7 below 10 m, 0.5 in [10, 20) m, 0.1 from 20 m on.
    """
    bins = np.digitize(np.asarray(depth_m), config.granular_depth_edges_m, right=False)
    return np.asarray(config.granular_drop_probs, dtype=np.float64)[bins]


def granular_holes(
    mask: np.ndarray,
    seg: np.ndarray,
    depth: np.ndarray,
    rng: np.random.Generator,
    config: NoiseConfig = NoiseConfig(),
) -> np.ndarray:
    """Which pixels of M the granular noise removes.

    The image is tiled by ``cell_px`` square cells (grid shifted by a random offset); each cell
    draws one uniform u, and a pixel of a ``granular_classes`` object in M is dropped when
    u < :func:`granular_drop_probability` of its depth. Cells of uniform depth are thus dropped as
    a unit with that probability. Pixels of other classes (lane markings included) are never
    dropped.

    Args:
        mask: (H, W) bool, M.
        seg: (H, W) integer labels; depth: (H, W) metres.

    Returns:
        (H, W) bool, True where a hole is punched.
    """
    seg, depth = _check_seg_depth(seg, depth)
    h, w = seg.shape
    cell = config.cell_px
    off_y, off_x = rng.integers(0, cell, size=2)
    cy = (np.arange(h) + off_y) // cell
    cx = (np.arange(w) + off_x) // cell
    u = rng.random((int(cy[-1]) + 1, int(cx[-1]) + 1))
    u_px = u[cy[:, None], cx[None, :]]  # (H, W)
    candidates = np.asarray(mask, dtype=bool) & np.isin(seg, config.granular_classes)
    candidates &= ~np.isin(seg, config.thin_classes)
    return candidates & (u_px < granular_drop_probability(depth, config))


def noisy_mask(
    mask: np.ndarray,
    seg: np.ndarray,
    depth: np.ndarray,
    seed: int,
    config: NoiseConfig = NoiseConfig(),
) -> np.ndarray:
    """f(M): a saliency mask made to look like a real segmentation model's output.

    Args:
        mask: (H, W) bool, M (nonzero = salient).
        seg: (H, W) integer labels the mask was built from; depth: (H, W) metres.
        seed: e.g. from :func:`frame_seed`; the same seed gives the same output.
        config: noise parameters.

    Returns:
        (H, W) float32 in [0, 1]. Guarantees:

        * a pixel of M is either 0 (blob dropout or granular hole) or in
          [``min_intensity``, 1];
        * a pixel of M whose label is in ``thin_classes`` (lane markings) is never dropped: its
          value is in [``min_intensity``, 1];
        * a pixel outside M is 0 unless it lies within ``false_positive_radius_px`` of M.
    """
    m = np.asarray(mask, dtype=bool)
    seg, depth = _check_seg_depth(seg, depth)
    if m.shape != seg.shape or m.ndim != 2:
        raise ValueError(f"mask {m.shape} must be (H, W) and match seg {seg.shape}")
    rng = np.random.default_rng(seed)
    noise_args = (config.blob_scale_px_m, config.min_period_px, config.max_period_px)
    intensity_noise = depth_scaled_noise(depth, rng, *noise_args)
    dropout_noise = depth_scaled_noise(depth, rng, *noise_args)
    false_positive_noise = depth_scaled_noise(depth, rng, *noise_args)
    holes = granular_holes(m, seg, depth, rng, config)

    intensity = config.intensity_mean + config.intensity_gain * intensity_noise
    intensity = np.clip(intensity, config.min_intensity, 1.0)
    out = np.where(m, intensity, 0.0)

    thin = np.isin(seg, config.thin_classes)
    out[m & ~thin & (dropout_noise < config.dropout_threshold)] = 0.0
    out[holes] = 0.0

    near = dilate(m, config.false_positive_radius_px) & ~m
    excess = false_positive_noise - config.false_positive_threshold
    false_positive = near & (excess > 0)
    out[false_positive] = np.clip(config.false_positive_gain * excess[false_positive], 0.0, 1.0)
    return out.astype(np.float32)


def noisy_masks(
    masks: np.ndarray,
    seg: np.ndarray,
    depth: np.ndarray,
    seeds: tuple[int, ...] | list[int],
    config: NoiseConfig = NoiseConfig(),
) -> np.ndarray:
    """:func:`noisy_mask` per camera: masks, seg, depth (K, H, W) and K seeds -> (K, H, W) float32."""
    masks = np.asarray(masks)
    if masks.ndim != 3 or len(seeds) != masks.shape[0]:
        raise ValueError(f"need masks (K, H, W) and K seeds, got {masks.shape} and {len(seeds)}")
    return np.stack([noisy_mask(masks[k], seg[k], depth[k], seeds[k], config) for k in range(masks.shape[0])])


def frame_seed(episode_seed: int, episode: int, frame: int, camera: int) -> int:
    """The seed of f for one camera image: a deterministic mix of four non-negative integers.

    Uses ``np.random.SeedSequence`` (no Python ``hash``), so collectors and datasets agree.
    Returns an int in [0, 2**63).
    """
    parts = (episode_seed, episode, frame, camera)
    if any(int(p) != p or p < 0 for p in parts):
        raise ValueError(f"frame_seed needs non-negative integers, got {parts}")
    state = np.random.SeedSequence([int(p) for p in parts]).generate_state(2, np.uint32)
    return int((int(state[0]) << 31) ^ int(state[1]))


# --------------------------------------------------------------------------------------------
# Attention target
# --------------------------------------------------------------------------------------------


def _area_weights(n_in: int, n_out: int) -> np.ndarray:
    """(n_out, n_in) weights: the fraction of output cell i that input pixel j covers.

    Cell i spans [i * n_in / n_out, (i + 1) * n_in / n_out) in pixel units; pixel j spans
    [j, j + 1). Each row sums to 1.
    """
    edges = np.arange(n_out + 1, dtype=np.float64) * (n_in / n_out)
    j = np.arange(n_in, dtype=np.float64)[None, :]
    overlap = np.minimum(edges[1:, None], j + 1.0) - np.maximum(edges[:-1, None], j)
    return np.clip(overlap, 0.0, None) / (n_in / n_out)


def area_resize(masks: np.ndarray, grid: tuple[int, int]) -> np.ndarray:
    """Exact area averaging of ``masks (..., H, W)`` to ``(..., h, w)`` float64.

    Each output cell is the mean of the input over the cell's footprint, with pixels that the
    cell boundary cuts weighted by the covered fraction; for a binary mask that is the fraction
    of salient area. Any sizes work (divisible or not, down or up).
    """
    masks = np.asarray(masks, dtype=np.float64)
    if masks.ndim < 2:
        raise ValueError(f"masks must be (..., H, W), got shape {masks.shape}")
    h, w = grid
    if h < 1 or w < 1:
        raise ValueError(f"grid must be positive, got {grid}")
    rows = _area_weights(masks.shape[-2], h)  # (h, H)
    cols = _area_weights(masks.shape[-1], w)  # (w, W)
    return np.einsum("iy,...yx,jx->...ij", rows, masks, cols)


def attention_target(masks: np.ndarray, grid: tuple[int, int]) -> np.ndarray:
    """The attention-loss target distribution over the K * h * w image tokens.

    Args:
        masks: (K, H, W) or (B, K, H, W), bool or float in [0, 1]; cameras in token order.
        grid: (h, w) token grid of one camera.

    Returns:
        (K*h*w,) or (B, K*h*w) float32; token index = cam * h * w + row * w + col. Each cell holds
        the salient fraction of its footprint (:func:`area_resize`), then each sample is divided
        by its sum. A sample whose masks are all zero gives all zeros (no NaN).
    """
    masks = np.asarray(masks)
    if masks.ndim not in (3, 4):
        raise ValueError(f"masks must be (K, H, W) or (B, K, H, W), got shape {masks.shape}")
    cells = area_resize(masks, grid)  # (..., K, h, w)
    flat = cells.reshape(*cells.shape[:-3], -1)  # (..., K*h*w)
    total = flat.sum(axis=-1, keepdims=True)
    safe = np.where(total > 0, total, 1.0)
    return np.where(total > 0, flat / safe, 0.0).astype(np.float32)

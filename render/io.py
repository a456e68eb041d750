"""Savers and loaders for rendered frames; every file is written atomically.

* ``seg``: ``(H, W) uint8`` CARLA label IDs (``render.labels``), as 8-bit grey PNG or palette RGB PNG.
* ``depth``: ``(H, W) float32`` metres, as ``.npy`` or as CARLA's 24-bit RGB PNG encoding
  ``depth = (R + 256 G + 65536 B) / (2^24 - 1) * 1000 m`` (far plane 1000 m).
* ``rgb``: ``(H, W, 3) uint8`` in RGB order (files are written the way image viewers expect).
"""

from __future__ import annotations

import io
import os

import cv2
import numpy as np

from sumodrive.harness.core.atomic import atomic_write_bytes
from sumodrive.render.labels import CARLA_PALETTE, NUM_LABELS

#: CARLA's depth encoding: far plane and the largest 24-bit value.
CARLA_DEPTH_FAR_M = 1000.0
CARLA_DEPTH_MAX = (1 << 24) - 1


def _encode_png(image: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", image)
    if not ok:
        raise OSError("cv2 could not encode the PNG")
    return buf.tobytes()


def _read_png(path: str | os.PathLike, flags: int) -> np.ndarray:
    image = cv2.imread(str(path), flags)
    if image is None:
        raise OSError(f"cannot read image {path}")
    return image


def _check_seg(seg: np.ndarray) -> np.ndarray:
    seg = np.asarray(seg)
    if seg.ndim != 2 or seg.dtype != np.uint8:
        raise ValueError(f"seg must be (H, W) uint8, got {seg.dtype} {seg.shape}")
    if seg.size and seg.max() >= NUM_LABELS:
        raise ValueError(f"seg holds label {seg.max()}, beyond the {NUM_LABELS} CARLA labels")
    return seg


def _check_rgb(rgb: np.ndarray) -> np.ndarray:
    rgb = np.asarray(rgb)
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise ValueError(f"rgb must be (H, W, 3) uint8, got {rgb.dtype} {rgb.shape}")
    return rgb


def colorize_seg(seg: np.ndarray) -> np.ndarray:
    """``(H, W, 3) uint8`` RGB image of the CARLA palette colour of each label in ``seg (H, W)``."""
    return CARLA_PALETTE[_check_seg(seg)]


def save_seg_png(path: str | os.PathLike, seg: np.ndarray) -> None:
    """Write label IDs ``seg (H, W) uint8`` as an 8-bit single-channel PNG."""
    atomic_write_bytes(path, _encode_png(_check_seg(seg)))


def load_seg_png(path: str | os.PathLike) -> np.ndarray:
    """Read an 8-bit label PNG back into ``(H, W) uint8``."""
    return _read_png(path, cv2.IMREAD_UNCHANGED)


def save_seg_color_png(path: str | os.PathLike, seg: np.ndarray) -> None:
    """Write ``seg (H, W) uint8`` as an RGB PNG in the CARLA palette."""
    save_rgb_png(path, colorize_seg(seg))


def save_rgb_png(path: str | os.PathLike, rgb: np.ndarray) -> None:
    """Write ``rgb (H, W, 3) uint8`` (RGB order) as a PNG."""
    atomic_write_bytes(path, _encode_png(np.ascontiguousarray(_check_rgb(rgb)[:, :, ::-1])))


def load_rgb_png(path: str | os.PathLike) -> np.ndarray:
    """Read a colour PNG as ``(H, W, 3) uint8`` in RGB order."""
    return np.ascontiguousarray(_read_png(path, cv2.IMREAD_COLOR)[:, :, ::-1])


def encode_depth_carla(depth: np.ndarray) -> np.ndarray:
    """CARLA 24-bit depth encoding of ``depth (H, W)`` metres: ``(H, W, 3) uint8`` RGB.

    ``value = round(clip(depth / 1000, 0, 1) * (2^24 - 1))``, R = low byte, G = middle, B = high.
    Depths beyond 1000 m, inf (sky) and NaN encode as 1000 m.
    """
    d = np.asarray(depth, dtype=np.float64)
    if d.ndim != 2:
        raise ValueError(f"depth must be (H, W), got {d.shape}")
    normalized = np.clip(np.nan_to_num(d / CARLA_DEPTH_FAR_M, nan=1.0, posinf=1.0, neginf=0.0), 0.0, 1.0)
    value = np.rint(normalized * CARLA_DEPTH_MAX).astype(np.uint32)
    out = np.empty(d.shape + (3,), dtype=np.uint8)
    out[..., 0] = value & 255
    out[..., 1] = (value >> 8) & 255
    out[..., 2] = (value >> 16) & 255
    return out


def decode_depth_carla(rgb: np.ndarray) -> np.ndarray:
    """Inverse of :func:`encode_depth_carla`: ``(H, W, 3) uint8`` RGB -> ``(H, W) float32`` metres."""
    e = _check_rgb(rgb).astype(np.float64)
    value = e[..., 0] + 256.0 * e[..., 1] + 65536.0 * e[..., 2]
    return (value / CARLA_DEPTH_MAX * CARLA_DEPTH_FAR_M).astype(np.float32)


def save_depth_png(path: str | os.PathLike, depth: np.ndarray) -> None:
    """Write ``depth (H, W)`` metres as a CARLA-encoded RGB PNG (the file's R channel holds R)."""
    save_rgb_png(path, encode_depth_carla(depth))


def load_depth_png(path: str | os.PathLike) -> np.ndarray:
    """Read a CARLA-encoded depth PNG as ``(H, W) float32`` metres."""
    return decode_depth_carla(load_rgb_png(path))


def save_depth_npy(path: str | os.PathLike, depth: np.ndarray) -> None:
    """Write ``depth (H, W)`` metres as a float32 ``.npy`` file."""
    d = np.asarray(depth, dtype=np.float32)
    if d.ndim != 2:
        raise ValueError(f"depth must be (H, W), got {d.shape}")
    buf = io.BytesIO()
    np.save(buf, d)
    atomic_write_bytes(path, buf.getvalue())


def load_depth_npy(path: str | os.PathLike) -> np.ndarray:
    """Read a depth ``.npy`` file as ``(H, W) float32`` metres."""
    return np.load(path).astype(np.float32, copy=False)

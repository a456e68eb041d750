"""Camera geometry: world -> camera transforms, intrinsics and frustum culling.

Frames (``harness/core/types.py``):

* world: x east, y north, z up, metres;
* ego: x forward, y left, z up, origin at the car's centre on the ground;
* camera: x right, y down, z forward (the optical axis), origin at the lens.

A camera point ``p_cam`` projects to pixel coordinates ``(u, v) = (fx x / z + cx, fy y / z + cy)``;
pixel ``(i, j)`` (column, row) has its centre at ``(i + 0.5, j + 0.5)``.
"""

from __future__ import annotations

import math

import numpy as np

from sumodrive.harness.core.types import CameraSpec, Pose


def camera_yaw_world_rad(pose: Pose, spec: CameraSpec) -> float:
    """Heading of the camera's optical axis in the world frame, radians (0 = east, CCW)."""
    return float(pose.heading_rad + math.radians(spec.yaw_deg))


def camera_position_world(pose: Pose, spec: CameraSpec) -> np.ndarray:
    """(3,) position of the camera's centre in the world frame, metres."""
    c, s = math.cos(pose.heading_rad), math.sin(pose.heading_rad)
    return np.array(
        [
            pose.x_m + c * spec.x_m - s * spec.y_m,
            pose.y_m + s * spec.x_m + c * spec.y_m,
            spec.z_m,
        ]
    )


def _cos_sin_deg(angle_deg: float) -> tuple[float, float]:
    """cos and sin of an angle in degrees, exact (0, +-1) at multiples of 90 deg, so that a camera
    pitched straight down or rolled upside down has an exactly axis-aligned rotation."""
    quarter = angle_deg / 90.0
    if quarter == round(quarter):
        return ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[int(round(quarter)) % 4]
    a = math.radians(angle_deg)
    return math.cos(a), math.sin(a)


def world_to_camera(pose: Pose, spec: CameraSpec) -> np.ndarray:
    """(4, 4) homogeneous transform taking world points to the camera frame (x right, y down, z fwd).

    The ego stands on the ground (z = 0); the camera sits at ``(spec.x_m, spec.y_m, spec.z_m)`` in the
    ego frame, turned by ``spec.yaw_deg`` to the left, then pitched by ``spec.pitch_deg`` (up) and
    rolled by ``spec.roll_deg`` (clockwise seen from behind), as ``CameraSpec`` describes. A camera
    with no pitch and no roll takes the yaw-only expressions, whose matrices (and pixels) predate
    pitch and roll.
    """
    yaw = camera_yaw_world_rad(pose, spec)
    c, s = math.cos(yaw), math.sin(yaw)
    if spec.pitch_deg == 0.0 and spec.roll_deg == 0.0:
        # Rows are the camera axes expressed in the world frame.
        rot = np.array(
            [
                [s, -c, 0.0],  # x right = -(left) = -(-sin, cos, 0)
                [0.0, 0.0, -1.0],  # y down = -up
                [c, s, 0.0],  # z forward
            ]
        )
    else:
        cp, sp = _cos_sin_deg(spec.pitch_deg)
        cr, sr = _cos_sin_deg(spec.roll_deg)
        # The camera body's forward / left / up axes are Rz(yaw) Ry(-pitch) Rx(roll) applied to the
        # ego's; in the world frame: forward (c cp, s cp, sp), left (-c sp sr - s cr, -s sp sr + c cr,
        # cp sr), up (-c sp cr + s sr, -s sp cr - c sr, cp cr). Camera x = -left, y = -up, z = forward.
        rot = np.array(
            [
                [c * sp * sr + s * cr, s * sp * sr - c * cr, -cp * sr],
                [c * sp * cr - s * sr, s * sp * cr + c * sr, -cp * cr],
                [c * cp, s * cp, sp],
            ]
        )
    out = np.eye(4)
    out[:3, :3] = rot
    out[:3, 3] = -rot @ camera_position_world(pose, spec)
    return out


def intrinsics(spec: CameraSpec) -> np.ndarray:
    """(3, 3) pinhole matrix of ``spec`` in pixels (``CameraSpec.intrinsics``)."""
    return np.asarray(spec.intrinsics(), dtype=np.float64)


def project_points(points_cam: np.ndarray, K: np.ndarray) -> np.ndarray:
    """Pixel coordinates ``(N, 2)`` (u, v) of camera-frame points ``(N, 3)``; z must be > 0."""
    p = np.asarray(points_cam, dtype=np.float64)
    z = p[:, 2]
    return np.stack([K[0, 0] * p[:, 0] / z + K[0, 2], K[1, 1] * p[:, 1] / z + K[1, 2]], axis=1)


def frustum_planes(
    world_to_cam: np.ndarray, K: np.ndarray, width_px: int, height_px: int, near_m: float, far_m: float
) -> np.ndarray:
    """(6, 4) planes ``(a, b, c, d)`` in the world frame; a point ``p`` is inside when every
    ``a px + b py + c pz + d >= 0``. Order: near, far, left, right, top, bottom.

    The side planes pass through the lens and the image borders (u = 0, u = W, v = 0, v = H).
    """
    fx, fy, cx, cy = float(K[0, 0]), float(K[1, 1]), float(K[0, 2]), float(K[1, 2])
    # Planes in the camera frame: n . p_cam + d >= 0.
    cam = np.array(
        [
            [0.0, 0.0, 1.0, -near_m],  # z >= near
            [0.0, 0.0, -1.0, far_m],  # z <= far
            [fx, 0.0, cx, 0.0],  # u >= 0  <=> fx x + cx z >= 0
            [-fx, 0.0, width_px - cx, 0.0],  # u <= W
            [0.0, fy, cy, 0.0],  # v >= 0
            [0.0, -fy, height_px - cy, 0.0],  # v <= H
        ]
    )
    # p_cam = R p_w + t  =>  n . (R p_w + t) + d = (R^T n) . p_w + (n . t + d)
    rot = world_to_cam[:3, :3]
    t = world_to_cam[:3, 3]
    out = np.empty((6, 4))
    out[:, :3] = cam[:, :3] @ rot
    out[:, 3] = cam[:, :3] @ t + cam[:, 3]
    return out


def aabb_in_frustum(
    boxes: np.ndarray,
    world_to_cam: np.ndarray,
    K: np.ndarray,
    width_px: int,
    height_px: int,
    near_m: float,
    far_m: float,
) -> np.ndarray:
    """Which axis-aligned world boxes may be visible: ``(M,)`` bool.

    ``boxes (M, 2, 3)`` holds each box's min and max corner in the world frame. Conservative: a box
    is dropped only when it lies entirely outside one frustum plane, so a partly visible box is
    always kept (a few invisible boxes near the frustum's corners are kept as well).
    """
    b = np.asarray(boxes, dtype=np.float64)
    if b.ndim != 3 or b.shape[1:] != (2, 3):
        raise ValueError(f"boxes must have shape (M, 2, 3), got {b.shape}")
    planes = frustum_planes(world_to_cam, K, width_px, height_px, near_m, far_m)
    lo, hi = b[:, 0, :], b[:, 1, :]  # (M, 3)
    normals = planes[:, :3]  # (6, 3)
    # The box corner furthest along each plane's normal ("positive vertex"), (M, 6, 3).
    pos = np.where(normals[None, :, :] >= 0.0, hi[:, None, :], lo[:, None, :])
    dist = np.einsum("mpk,pk->mp", pos, normals) + planes[None, :, 3]  # (M, 6)
    return np.all(dist >= 0.0, axis=1)

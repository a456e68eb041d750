import math

import numpy as np
import pytest

from sumodrive.harness.core.types import CameraSpec, Pose, default_rig
from sumodrive.render.camera import (
    aabb_in_frustum,
    camera_position_world,
    frustum_planes,
    intrinsics,
    project_points,
    world_to_camera,
)

F_PX = 150.0 / math.tan(math.radians(30.0))  # 259.8076... for 300 px at 60 deg


def _rig():
    left, central, right = default_rig()
    return left, central, right


def _to_cam(m, p):
    return (m @ np.append(np.asarray(p, dtype=float), 1.0))[:3]


def test_intrinsics_of_default_camera():
    K = intrinsics(_rig()[1])
    np.testing.assert_allclose(K, [[F_PX, 0, 150.0], [0, F_PX, 150.0], [0, 0, 1]])


def test_point_ahead_maps_to_principal_point_with_its_depth():
    _, central, _ = _rig()
    pose = Pose(10.0, 20.0, 0.3)
    p = (10.0 + 10.0 * math.cos(0.3), 20.0 + 10.0 * math.sin(0.3), 2.0)
    pc = _to_cam(world_to_camera(pose, central), p)
    np.testing.assert_allclose(pc, [0.0, 0.0, 10.0], atol=1e-12)
    uv = project_points(pc[None], intrinsics(central))[0]
    np.testing.assert_allclose(uv, [150.0, 150.0], atol=1e-9)


@pytest.mark.parametrize("cam_index, bearing_deg", [(0, 60.0), (2, -60.0)])
def test_side_cameras_look_along_their_yaw(cam_index, bearing_deg):
    spec = _rig()[cam_index]
    pose = Pose(-3.0, 4.0, 1.0)
    ang = 1.0 + math.radians(bearing_deg)
    p = (-3.0 + 7.0 * math.cos(ang), 4.0 + 7.0 * math.sin(ang), 2.0)
    np.testing.assert_allclose(_to_cam(world_to_camera(pose, spec), p), [0.0, 0.0, 7.0], atol=1e-12)


def test_heading_north_axes():
    _, central, _ = _rig()
    m = world_to_camera(Pose(0.0, 0.0, math.pi / 2), central)
    # Facing north: east is to the right (+x), north is forward (+z), up is -y.
    np.testing.assert_allclose(_to_cam(m, (5.0, 0.0, 2.0)), [5.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(_to_cam(m, (0.0, 10.0, 3.0)), [0.0, -1.0, 10.0], atol=1e-12)
    np.testing.assert_allclose(_to_cam(m, (-2.0, 4.0, 0.0)), [-2.0, 2.0, 4.0], atol=1e-12)


def test_heading_west_and_left_camera():
    left, central, _ = _rig()
    m = world_to_camera(Pose(1.0, 1.0, math.pi), central)
    # Facing west, a point west of the ego is straight ahead; one to the south is on the left.
    np.testing.assert_allclose(_to_cam(m, (-9.0, 1.0, 2.0)), [0.0, 0.0, 10.0], atol=1e-12)
    np.testing.assert_allclose(_to_cam(m, (1.0, -2.0, 2.0)), [-3.0, 0.0, 0.0], atol=1e-12)
    # The left camera (yaw +60 deg) of a west-facing ego looks 60 deg south of west.
    ml = world_to_camera(Pose(1.0, 1.0, math.pi), left)
    ang = math.pi + math.radians(60.0)
    pc = _to_cam(ml, (1.0 + 4.0 * math.cos(ang), 1.0 + 4.0 * math.sin(ang), 2.0))
    np.testing.assert_allclose(pc, [0.0, 0.0, 4.0], atol=1e-12)


def test_camera_offset_in_ego_frame_rotates_with_heading():
    spec = CameraSpec("c", x_m=1.5, y_m=0.5, z_m=1.2)
    pose = Pose(10.0, 0.0, math.pi / 2)
    # Forward 1.5 m = north, left 0.5 m = west.
    np.testing.assert_allclose(camera_position_world(pose, spec), [9.5, 1.5, 1.2], atol=1e-12)
    m = world_to_camera(pose, spec)
    np.testing.assert_allclose(_to_cam(m, (9.5, 1.5, 1.2)), [0.0, 0.0, 0.0], atol=1e-12)
    rot = m[:3, :3]
    np.testing.assert_allclose(rot @ rot.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(rot) == pytest.approx(1.0)


def _central_setup():
    _, central, _ = _rig()
    m = world_to_camera(Pose(0.0, 0.0, 0.0), central)  # looking east, lens at (0, 0, 2)
    return m, intrinsics(central)


def test_frustum_planes_contain_the_optical_axis_point():
    m, K = _central_setup()
    planes = frustum_planes(m, K, 300, 300, 0.1, 100.0)
    inside = planes[:, :3] @ np.array([50.0, 0.0, 2.0]) + planes[:, 3]
    assert np.all(inside > 0)
    # Behind the lens fails the near plane only; beyond 100 m fails the far plane only.
    behind = planes[:, :3] @ np.array([-1.0, 0.0, 2.0]) + planes[:, 3]
    assert behind[0] < 0 and np.all(behind[1:2] > 0)
    beyond = planes[:, :3] @ np.array([101.0, 0.0, 2.0]) + planes[:, 3]
    assert beyond[1] < 0 and beyond[0] > 0


def test_aabb_in_frustum_hand_cases():
    m, K = _central_setup()
    boxes = np.array(
        [
            [[9.0, -1.0, 0.0], [11.0, 1.0, 3.0]],  # straight ahead
            [[-12.0, -1.0, 0.0], [-10.0, 1.0, 3.0]],  # behind
            [[150.0, -1.0, 0.0], [160.0, 1.0, 3.0]],  # beyond far
            [[9.0, 5.0, 0.0], [11.0, 20.0, 3.0]],  # across the left edge (tan 30 * 10 = 5.77 m)
            [[9.0, 8.0, 0.0], [11.0, 20.0, 3.0]],  # wholly left of the 30 deg half-angle
            [[-1.0, -1.0, 0.0], [1.0, 1.0, 3.0]],  # contains the lens
            [[9.0, -1.0, 8.5], [11.0, 1.0, 9.0]],  # above the top edge (2 + 6.35 m at 11 m)
        ]
    )
    got = aabb_in_frustum(boxes, m, K, 300, 300, 0.1, 100.0)
    assert got.tolist() == [True, False, False, True, False, True, False]


def test_aabb_in_frustum_never_drops_a_visible_box():
    rng = np.random.default_rng(3)
    m, K = _central_setup()
    lo = rng.uniform([-20, -40, -5], [80, 40, 10], (400, 3))
    boxes = np.stack([lo, lo + rng.uniform(0.2, 8.0, (400, 3))], axis=1)
    keep = aabb_in_frustum(boxes, m, K, 300, 300, 0.1, 60.0)
    # Sample points in each box; any that projects into the image between near and far => kept.
    t = rng.uniform(size=(400, 200, 3))
    pts = boxes[:, :1, :] + t * (boxes[:, 1:, :] - boxes[:, :1, :])  # (M, S, 3)
    pc = pts @ m[:3, :3].T + m[:3, 3]
    z = pc[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = K[0, 0] * pc[..., 0] / z + K[0, 2]
        v = K[1, 1] * pc[..., 1] / z + K[1, 2]
    vis = ((z > 0.1) & (z < 60.0) & (u >= 0) & (u <= 300) & (v >= 0) & (v <= 300)).any(axis=1)
    assert vis.sum() > 20 and (~vis).sum() > 20
    assert np.all(keep[vis])
    assert (~keep).sum() > 0


def test_aabb_in_frustum_rejects_bad_shape():
    m, K = _central_setup()
    with pytest.raises(ValueError):
        aabb_in_frustum(np.zeros((3, 3)), m, K, 300, 300, 0.1, 10.0)


# ------------------------------------------------------------------ pitch and roll (CARLA's axes)


def _carla_axes(pitch_deg, yaw_deg, roll_deg):
    """Forward, right, up of a CARLA rotation in CARLA's left-handed frame (x fwd, y right, z up):
    the columns of CARLA's Transform matrix, written here independently of the renderer."""
    p, y, r = np.radians([pitch_deg, yaw_deg, roll_deg])
    cp, sp, cy, sy, cr, sr = np.cos(p), np.sin(p), np.cos(y), np.sin(y), np.cos(r), np.sin(r)
    forward = np.array([cp * cy, cp * sy, sp])
    right = np.array([cy * sp * sr - sy * cr, sy * sp * sr + cy * cr, -cp * sr])
    up = np.array([-cy * sp * cr - sy * sr, -sy * sp * cr + cy * sr, cp * cr])
    return forward, right, up


def test_pitch_and_roll_turn_the_camera_as_carla_turns_its_sensors():
    """A CARLA camera mounted with (pitch, yaw, roll) looks along its forward axis with its right
    axis to the image's right; in sumodrive's right-handed ego frame the same mount is y and yaw
    mirrored. Checked for random mounts on an ego facing east at the origin (world = ego frame)."""
    rng = np.random.default_rng(7)
    flip = np.array([1.0, -1.0, 1.0])  # CARLA <-> sumodrive: y mirrored
    for pitch, yaw, roll in rng.uniform(-180.0, 180.0, (20, 3)):
        forward, right, up = _carla_axes(pitch, yaw, roll)
        spec = CameraSpec("c", yaw_deg=-yaw, pitch_deg=pitch, roll_deg=roll, x_m=1.0, y_m=-0.5, z_m=1.5)
        m = world_to_camera(Pose(0.0, 0.0, 0.0), spec)
        lens = np.array([1.0, -0.5, 1.5])
        for d_cam, d_carla in (([1.0, 0.0, 0.0], right), ([0.0, -1.0, 0.0], up), ([0.0, 0.0, 1.0], forward)):
            np.testing.assert_allclose(_to_cam(m, lens + 3.0 * d_carla * flip), 3.0 * np.array(d_cam), atol=1e-12)


def test_pitch_down_puts_the_horizon_above_the_centre():
    """Pitched down by 10 deg, a far point at the lens's height straight ahead projects f tan(10 deg)
    above the principal point; a point on the new optical axis lands on it."""
    _, central, _ = _rig()
    spec = CameraSpec("c", pitch_deg=-10.0)
    m, K = world_to_camera(Pose(0.0, 0.0, 0.0), spec), intrinsics(spec)
    uv = project_points(_to_cam(m, (1000.0, 0.0, 2.0))[None], K)[0]
    np.testing.assert_allclose(uv, [150.0, 150.0 - F_PX * math.tan(math.radians(10.0))], atol=1e-6)
    down = (10.0 * math.cos(math.radians(10.0)), 0.0, 2.0 - 10.0 * math.sin(math.radians(10.0)))
    np.testing.assert_allclose(_to_cam(m, down), [0.0, 0.0, 10.0], atol=1e-12)
    assert central.pitch_deg == 0.0 and central.roll_deg == 0.0


def test_right_angles_are_exact_and_no_pitch_keeps_the_yaw_only_matrix():
    straight_down = world_to_camera(Pose(0.0, 0.0, 0.0), CameraSpec("c", pitch_deg=-90.0, z_m=50.0))
    # looking down with the car's forward (east) at the image's top: x right = south, y down = west
    np.testing.assert_array_equal(straight_down[:3, :3], [[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    upside_down = world_to_camera(Pose(0.0, 0.0, 0.0), CameraSpec("c", roll_deg=180.0))
    np.testing.assert_array_equal(np.abs(upside_down[:3, :3]), [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
    pose = Pose(3.0, -4.0, 0.7)
    for spec in default_rig():
        yaw = pose.heading_rad + math.radians(spec.yaw_deg)
        c, s = math.cos(yaw), math.sin(yaw)
        expected = np.array([[s, -c, 0.0], [0.0, 0.0, -1.0], [c, s, 0.0]])
        assert world_to_camera(pose, spec)[:3, :3].tobytes() == expected.tobytes()

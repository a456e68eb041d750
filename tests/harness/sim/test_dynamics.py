import math
from dataclasses import replace

import numpy as np
import pytest

from sumodrive.harness.core.types import Control, Pose
from sumodrive.harness.sim.dynamics import (
    GRAVITY_MPS2,
    EgoState,
    VehicleParams,
    longitudinal_accel_mps2,
    step,
    wrap_angle,
)

FRICTIONLESS = replace(VehicleParams(), rolling_resistance=0.0, drag_coefficient=0.0)


def drive(state, control, dt_s, n, params):
    for _ in range(n):
        state = step(state, control, dt_s, params)
    return state


def test_constant_speed_straight_covers_speed_times_time():
    # 2 s at 20 m/s with no resistance and no pedal: 40 m along the heading (here north).
    s = EgoState(10.0, -5.0, math.pi / 2, speed_mps=20.0)
    s = drive(s, Control(), 0.1, 20, FRICTIONLESS)
    assert s.speed_mps == pytest.approx(20.0)
    assert s.x_m == pytest.approx(10.0, abs=1e-9)
    assert s.y_m == pytest.approx(35.0, abs=1e-9)


def test_coasting_distance_matches_integral_of_speed():
    # Default resistances at 20 m/s: c_rr g + k v^2 = 0.14715 + 0.000264 * 400 = 0.25275 m/s^2.
    # Over 2 s the speed falls by ~0.505 m/s, distance ~ 40 - 0.5 * 0.25275 * 4 = 39.4945 m.
    p = VehicleParams()
    assert p.drag_per_speed2 == pytest.approx(0.000264)
    s = drive(EgoState(0.0, 0.0, 0.0, 20.0), Control(), 0.1, 20, p)
    assert s.x_m == pytest.approx(39.4945, abs=0.01)
    assert s.speed_mps == pytest.approx(20.0 - 2 * 0.25275, abs=0.01)


def test_full_brake_stops_in_v2_over_2a():
    # From 10 m/s: d = 100 / (2 * (8 + 0.015 * 9.81)) = 6.137 m (drag shortens it by ~1 cm).
    p = VehicleParams()
    expected_m = 10.0**2 / (2 * (8.0 + 0.015 * GRAVITY_MPS2))
    assert expected_m == pytest.approx(6.137, abs=1e-3)
    s = drive(EgoState(0.0, 0.0, 0.0, 10.0), Control(brake=1.0), 0.1, 30, p)
    assert s.speed_mps == 0.0
    assert s.x_m == pytest.approx(expected_m, abs=0.05)
    assert s.x_m < expected_m  # drag only helps


def test_braking_to_a_stop_stays_stopped_and_never_reverses():
    p = VehicleParams()
    s = EgoState(0.0, 0.0, 0.0, 0.5)
    s = step(s, Control(brake=1.0), 0.1, p)
    assert s.speed_mps == 0.0
    x_stop = s.x_m
    # 0.5 m/s at ~8.15 m/s^2 stops after 0.0614 s: 0.5 * 0.5 * 0.0614 = 0.0153 m.
    assert x_stop == pytest.approx(0.5 * 0.5 * 0.5 / 8.14715, abs=1e-3)
    for control in (Control(brake=1.0), Control(), Control(throttle=0.02)):
        # throttle 0.02 gives 0.07 m/s^2, less than rolling resistance 0.147 m/s^2: no motion.
        s = drive(s, control, 0.1, 10, p)
        assert s.speed_mps == 0.0
        assert s.x_m == x_stop


def test_throttle_from_rest_after_one_second():
    # dv/dt = a0 (1 - v / v_max) - c_rr g  (drag adds ~0.001 m/s over 1 s):
    # v(1) = A / B * (1 - exp(-B)),  A = 3.5 - 0.14715 = 3.35285,  B = 3.5 / 50 = 0.07.
    A, B = 3.5 - 0.015 * 9.81, 0.07
    expected = A / B * (1 - math.exp(-B))
    assert expected == pytest.approx(3.2382, abs=1e-4)
    s = drive(EgoState(0.0, 0.0, 0.0), Control(throttle=1.0), 0.1, 10, VehicleParams())
    assert s.speed_mps == pytest.approx(expected, abs=0.005)
    assert s.accel_mps2 > 0.0
    # Distance ~ integral of v ~ A/B (1 - (1 - e^-B)/B) = 1.637 m.
    assert s.x_m == pytest.approx(A / B * (1 - (1 - math.exp(-B)) / B), abs=0.01)


def test_engine_acceleration_falls_with_speed():
    p = VehicleParams()
    a0 = longitudinal_accel_mps2(0.0, 1.0, 0.0, p)
    a25 = longitudinal_accel_mps2(25.0, 1.0, 0.0, p)
    assert a0 == pytest.approx(3.5 - 0.14715)
    # 3.5 * 0.5 - 0.14715 - 0.000264 * 625 = 1.43785
    assert a25 == pytest.approx(1.43785)


def test_full_left_steer_drives_a_circle_of_wheelbase_over_tan():
    p = FRICTIONLESS
    radius = p.wheelbase_m / math.tan(p.max_steer_rad)
    assert radius == pytest.approx(4.1416, abs=1e-3)
    assert p.min_turning_radius_m == pytest.approx(radius)
    speed, n = 5.0, 100
    dt = 2 * math.pi * radius / speed / n
    start = EgoState(3.0, 4.0, 0.0, speed)
    s, rear = start, []
    for _ in range(n):
        s = step(s, Control(steer=-1.0), dt, p)
        rear.append((s.x_m - 1.45 * math.cos(s.heading_rad), s.y_m - 1.45 * math.sin(s.heading_rad)))
    assert s.x_m == pytest.approx(3.0, abs=1e-6)
    assert s.y_m == pytest.approx(4.0, abs=1e-6)
    assert abs(wrap_angle(s.heading_rad)) < 1e-6
    rear = np.array(rear)
    # Left turn from heading east: the circle's centre is north of the rear axle (1.55, 4.0).
    diameter = np.max(np.hypot(rear[:, 0] - 1.55, rear[:, 1] - 4.0))
    assert diameter == pytest.approx(2 * radius, abs=1e-3)
    assert rear[:, 1].min() == pytest.approx(4.0, abs=1e-6)


def test_positive_steer_turns_right():
    s = drive(EgoState(0.0, 0.0, 0.0, 5.0), Control(steer=0.5), 0.1, 5, FRICTIONLESS)
    assert s.heading_rad < 0.0
    assert s.y_m < 0.0
    assert s.steer_rad == pytest.approx(-0.5 * math.radians(35.0))


def test_heading_wraps_to_minus_pi_pi():
    s = EgoState(0.0, 0.0, 3.1, 5.0)
    s = drive(s, Control(steer=-1.0), 0.1, 3, FRICTIONLESS)
    # 3 steps of 0.5 m at curvature tan(35 deg) / 2.9 = 0.24145 1/m: +0.3622 rad -> 3.4622 - 2 pi.
    assert s.heading_rad == pytest.approx(3.1 + 1.5 * math.tan(math.radians(35)) / 2.9 - 2 * math.pi)
    assert -math.pi <= s.heading_rad < math.pi
    assert wrap_angle(math.pi) == pytest.approx(-math.pi)
    assert wrap_angle(-7.0) == pytest.approx(-7.0 + 2 * math.pi)


def test_steering_lag_is_first_order_and_off_by_default():
    lagged = replace(FRICTIONLESS, steer_time_constant_s=0.5)
    s = step(EgoState(0.0, 0.0, 0.0, 5.0), Control(steer=-1.0), 0.1, lagged)
    assert s.steer_rad == pytest.approx(math.radians(35.0) * (1 - math.exp(-0.2)))
    s = step(EgoState(0.0, 0.0, 0.0, 5.0), Control(steer=-1.0), 0.1, FRICTIONLESS)
    assert s.steer_rad == pytest.approx(math.radians(35.0))


def test_controls_are_clipped_and_dt_checked():
    s = step(EgoState(0.0, 0.0, 0.0), Control(throttle=5.0), 0.1, VehicleParams())
    s1 = step(EgoState(0.0, 0.0, 0.0), Control(throttle=1.0), 0.1, VehicleParams())
    assert s.speed_mps == s1.speed_mps
    with pytest.raises(ValueError):
        step(EgoState(0.0, 0.0, 0.0), Control(), 0.0)


def test_state_from_pose_round_trip():
    s = EgoState.at(Pose(1.0, 2.0, 4.0), speed_mps=-3.0)
    assert s.speed_mps == 0.0
    assert s.pose == Pose(1.0, 2.0, 4.0 - 2 * math.pi)


def test_state_box_is_the_footprint():
    assert EgoState(1.0, 2.0, 0.5).box() == (1.0, 2.0, 0.5, 4.9, 2.1)

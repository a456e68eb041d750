"""Ego dynamics: a kinematic bicycle model for a sedan.

Model
-----
* The state's pose ``(x_m, y_m, heading_rad)`` is the centre of the car's footprint (the contract's
  ``Pose``). The bicycle model itself moves the **rear axle**, which sits
  ``params.rear_axle_to_centre_m`` behind the centre (symmetric overhangs: half the wheelbase).
  The rear axle travels along the heading; the yaw rate is ``v * tan(steer) / wheelbase``, so at a
  fixed steering angle the rear axle drives a circle of radius ``wheelbase / tan(steer)``.
* Steering: ``Control.steer`` in [-1, 1] with negative = left. The road-wheel angle
  ``steer_rad = -steer * max_steer_rad`` is positive to the left (counter-clockwise, like headings).
  An optional first-order lag (``steer_time_constant_s > 0``) is integrated exactly; it is off by
  default (the wheel angle follows the command at once).
* Longitudinal (along the heading, never backwards):
  ``a = throttle * a_max(v) - brake * max_brake_mps2 - c_rr * g - k_drag * v**2`` with the engine's
  ``a_max(v) = max_accel_mps2 * max(0, 1 - v / top_speed_mps)`` and
  ``k_drag = 0.5 * rho * Cd * A / m``. Resistances only oppose motion: a car at rest stays at rest
  unless the drive beats them.

Integration (one call of ``step``)
----------------------------------
1. The wheel angle is updated first and held over the step.
2. The acceleration is evaluated at the step's midpoint speed (explicit midpoint / RK2) and held
   constant over the step; if the speed would cross zero the car stops at the exact time it reaches
   zero and stays there (no reverse).
3. The distance covered is the exact integral of that piecewise-linear speed, and the rear axle
   moves along an exact circular arc of that length (a straight line when the steer is zero).

So positions are exact for constant speed and steer (a full circle closes on itself), and stopping
distances are exact for constant deceleration.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sumodrive.harness.core.types import Control, Pose

GRAVITY_MPS2 = 9.81  # [m/s^2]


@dataclass(frozen=True)
class VehicleParams:
    """A sedan. Defaults: 4.9 m x 2.1 m, wheelbase 2.9 m, 1500 kg."""

    length_m: float = 4.9  # [m] footprint length
    width_m: float = 2.1  # [m] footprint width
    wheelbase_m: float = 2.9  # [m]
    rear_axle_to_centre_m: float = 1.45  # [m] rear axle sits this far behind the footprint centre
    max_steer_rad: float = math.radians(35.0)  # [rad] road-wheel angle at |steer| = 1
    steer_time_constant_s: float = 0.0  # [s] first-order steering lag; 0 = none
    max_accel_mps2: float = 3.5  # [m/s^2] engine acceleration at rest, full throttle
    top_speed_mps: float = 50.0  # [m/s] engine acceleration falls linearly to zero here
    max_brake_mps2: float = 8.0  # [m/s^2] deceleration at brake = 1
    rolling_resistance: float = 0.015  # [-] c_rr; deceleration c_rr * g while moving
    air_density_kgpm3: float = 1.2  # [kg/m^3]
    drag_coefficient: float = 0.3  # [-] Cd
    frontal_area_m2: float = 2.2  # [m^2]
    mass_kg: float = 1500.0  # [kg]

    @property
    def drag_per_speed2(self) -> float:
        """Aerodynamic deceleration per squared speed, ``0.5 rho Cd A / m``  # [1/m]."""
        return 0.5 * self.air_density_kgpm3 * self.drag_coefficient * self.frontal_area_m2 / self.mass_kg

    @property
    def min_turning_radius_m(self) -> float:
        """Radius of the rear axle's circle at full steer  # [m]."""
        return self.wheelbase_m / math.tan(self.max_steer_rad)


@dataclass(frozen=True)
class EgoState:
    """The ego after a step. Pose of the footprint centre; ``steer_rad`` positive = left;
    ``accel_mps2`` the mean longitudinal acceleration over the last step (speed change / dt)."""

    x_m: float
    y_m: float
    heading_rad: float
    speed_mps: float = 0.0
    steer_rad: float = 0.0
    accel_mps2: float = 0.0

    @classmethod
    def at(cls, pose: Pose, speed_mps: float = 0.0) -> EgoState:
        return cls(pose.x_m, pose.y_m, wrap_angle(pose.heading_rad), max(0.0, float(speed_mps)))

    @property
    def pose(self) -> Pose:
        return Pose(self.x_m, self.y_m, self.heading_rad)

    def box(self, params: VehicleParams | None = None) -> tuple[float, float, float, float, float]:
        """Footprint as ``(x_m, y_m, heading_rad, length_m, width_m)``, the box format of
        ``harness.eval.criteria``."""
        p = params or VehicleParams()
        return (self.x_m, self.y_m, self.heading_rad, p.length_m, p.width_m)


def wrap_angle(angle_rad: float) -> float:
    """Wrap an angle to [-pi, pi)."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


def _moving_accel_mps2(speed_mps: float, throttle: float, brake: float, params: VehicleParams) -> float:
    """Net acceleration of a moving car (resistances oppose forward motion)  # [m/s^2]."""
    v = max(0.0, speed_mps)
    engine = params.max_accel_mps2 * max(0.0, 1.0 - v / params.top_speed_mps)
    resist = brake * params.max_brake_mps2 + params.rolling_resistance * GRAVITY_MPS2
    return throttle * engine - resist - params.drag_per_speed2 * v * v


def longitudinal_accel_mps2(speed_mps: float, throttle: float, brake: float, params: VehicleParams) -> float:
    """Net acceleration along the heading at ``speed_mps`` for a given pedal input  # [m/s^2].

    At rest the resistances and the brake only cancel the drive (the result is never negative
    there): a car at rest does not roll backwards.
    """
    a = _moving_accel_mps2(speed_mps, throttle, brake, params)
    return max(0.0, a) if speed_mps <= 0.0 else a


def _advance_speed(v0: float, throttle: float, brake: float, dt_s: float, params: VehicleParams) -> tuple[float, float]:
    """Speed after ``dt_s`` and the distance covered, with the midpoint acceleration held constant.

    Returns ``(v1, distance_m)``; stops exactly at zero speed.
    """
    a_start = longitudinal_accel_mps2(v0, throttle, brake, params)
    if v0 <= 0.0 and a_start <= 0.0:
        return 0.0, 0.0
    v_mid = max(0.0, v0 + 0.5 * dt_s * a_start)
    a = _moving_accel_mps2(v_mid, throttle, brake, params)
    v1 = v0 + a * dt_s
    if v1 >= 0.0:
        return v1, 0.5 * (v0 + v1) * dt_s
    t_stop = -v0 / a  # a < 0 here
    return 0.0, 0.5 * v0 * t_stop


def _arc(x: float, y: float, heading: float, distance_m: float, curvature_pm: float):
    """Move a point along an arc of length ``distance_m`` and curvature ``curvature_pm`` [1/m]."""
    dpsi = distance_m * curvature_pm
    if abs(dpsi) < 1e-9:
        # Straight (second-order term keeps tiny curvatures accurate).
        mid = heading + 0.5 * dpsi
        return x + distance_m * math.cos(mid), y + distance_m * math.sin(mid), heading + dpsi
    radius = 1.0 / curvature_pm
    new_heading = heading + dpsi
    x1 = x + radius * (math.sin(new_heading) - math.sin(heading))
    y1 = y - radius * (math.cos(new_heading) - math.cos(heading))
    return x1, y1, new_heading


def step(state: EgoState, control: Control, dt_s: float, params: VehicleParams | None = None) -> EgoState:
    """Advance the ego by ``dt_s`` seconds under ``control`` (clipped to its valid range)."""
    if dt_s <= 0.0:
        raise ValueError(f"dt_s must be positive, got {dt_s}")
    p = params or VehicleParams()
    c = control.clipped()

    target_steer = -c.steer * p.max_steer_rad
    if p.steer_time_constant_s > 0.0:
        keep = math.exp(-dt_s / p.steer_time_constant_s)
        steer_rad = target_steer + (state.steer_rad - target_steer) * keep
    else:
        steer_rad = target_steer

    v1, distance_m = _advance_speed(state.speed_mps, c.throttle, c.brake, dt_s, p)

    b = p.rear_axle_to_centre_m
    cos_h, sin_h = math.cos(state.heading_rad), math.sin(state.heading_rad)
    rear_x, rear_y = state.x_m - b * cos_h, state.y_m - b * sin_h
    curvature = math.tan(steer_rad) / p.wheelbase_m
    rear_x, rear_y, heading = _arc(rear_x, rear_y, state.heading_rad, distance_m, curvature)
    x = rear_x + b * math.cos(heading)
    y = rear_y + b * math.sin(heading)

    # type(state)(...) is what dataclasses.replace builds, without its field-by-field overhead
    return type(state)(x, y, wrap_angle(heading), v1, steer_rad, (v1 - state.speed_mps) / dt_s)

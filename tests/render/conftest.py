"""Helpers the render tests share, as fixtures: hand-made snapshots and a real busy frame."""

from __future__ import annotations

import numpy as np
import pytest

from sumodrive.harness.core.types import Snapshot
from sumodrive.harness.runs.render_tool import choose_ego_pose
from sumodrive.harness.sim.world import World
from sumodrive.render.renderer import Renderer


def _snapshot(vehicles=(), pedestrians=(), lights=()) -> Snapshot:
    """vehicles: (id, type, x, y, heading, (l, w, h), (r, g, b)); pedestrians: (id, x, y, heading);
    lights: (tls, lane, state)."""
    v = list(vehicles)
    p = list(pedestrians)
    li = list(lights)
    return Snapshot(
        time_s=0.0,
        vehicle_ids=np.array([a[0] for a in v], dtype=object),
        vehicle_types=np.array([a[1] for a in v], dtype=object),
        vehicle_xyz=np.array([[a[2], a[3], 0.0] for a in v], float).reshape(-1, 3),
        vehicle_heading=np.array([a[4] for a in v], float),
        vehicle_size=np.array([a[5] for a in v], float).reshape(-1, 3),
        vehicle_speed=np.zeros(len(v)),
        vehicle_color=np.array([a[6] for a in v], np.uint8).reshape(-1, 3),
        pedestrian_ids=np.array([a[0] for a in p], dtype=object),
        pedestrian_xyz=np.array([[a[1], a[2], 0.0] for a in p], float).reshape(-1, 3),
        pedestrian_heading=np.array([a[3] for a in p], float),
        pedestrian_speed=np.zeros(len(p)),
        pedestrian_size=np.tile([0.5, 0.6, 1.75], (len(p), 1)),
        light_tls=np.array([a[0] for a in li], dtype=object),
        light_link_index=np.arange(len(li), dtype=np.int32),
        light_in_lane=np.array([a[1] for a in li], dtype=object),
        light_state=np.array([a[2] for a in li], dtype="<U1"),
        light_stop_line=np.zeros((len(li), 2, 2)),
    )


@pytest.fixture(scope="session")
def snapshot():
    """``snapshot(vehicles=(), pedestrians=(), lights=())``: a ``Snapshot`` holding just these actors."""
    return _snapshot


@pytest.fixture(scope="session")
def real_frame():
    """A busy town01 frame from SUMO, its renderer and the ego pose the render tool would choose."""
    with World("town01", "busy", seed=0) as w:
        for _ in range(30):
            snap = w.step()
        m = w.map
    pose, _ = choose_ego_pose(m, snap, 0)
    return Renderer(m), snap, pose

"""CARLA 0.9.13 semantic-segmentation label IDs and their CityScapes palette.

The renderer writes these IDs into ``seg (H, W) uint8``; masks and drawing code read them.
"""

from __future__ import annotations

import numpy as np

UNLABELED = 0
BUILDING = 1
FENCE = 2
OTHER = 3
PEDESTRIAN = 4
POLE = 5
ROAD_LINE = 6
ROAD = 7
SIDEWALK = 8
VEGETATION = 9
VEHICLE = 10
WALL = 11
TRAFFIC_SIGN = 12
SKY = 13
GROUND = 14
BRIDGE = 15
RAIL_TRACK = 16
GUARD_RAIL = 17
TRAFFIC_LIGHT = 18
STATIC = 19
DYNAMIC = 20
WATER = 21
TERRAIN = 22

#: Number of label IDs (0 .. 22).
NUM_LABELS = 23

#: (23, 3) uint8 RGB colour of each label ID (CARLA 0.9.13 ``CityScapesPalette``).
CARLA_PALETTE = np.array(
    [
        (0, 0, 0),  # 0 unlabeled
        (70, 70, 70),  # 1 building
        (100, 40, 40),  # 2 fence
        (55, 90, 80),  # 3 other
        (220, 20, 60),  # 4 pedestrian
        (153, 153, 153),  # 5 pole
        (157, 234, 50),  # 6 road line
        (128, 64, 128),  # 7 road
        (244, 35, 232),  # 8 sidewalk
        (107, 142, 35),  # 9 vegetation
        (0, 0, 142),  # 10 vehicle
        (102, 102, 156),  # 11 wall
        (220, 220, 0),  # 12 traffic sign
        (70, 130, 180),  # 13 sky
        (81, 0, 81),  # 14 ground
        (150, 100, 100),  # 15 bridge
        (230, 150, 140),  # 16 rail track
        (180, 165, 180),  # 17 guard rail
        (250, 170, 30),  # 18 traffic light
        (110, 190, 160),  # 19 static
        (170, 120, 50),  # 20 dynamic
        (45, 60, 150),  # 21 water
        (145, 170, 100),  # 22 terrain
    ],
    dtype=np.uint8,
)
CARLA_PALETTE.setflags(write=False)

#: Label ID -> CARLA 0.9.13 class name.
LABEL_NAMES: dict[int, str] = {
    UNLABELED: "Unlabeled",
    BUILDING: "Building",
    FENCE: "Fence",
    OTHER: "Other",
    PEDESTRIAN: "Pedestrian",
    POLE: "Pole",
    ROAD_LINE: "RoadLine",
    ROAD: "Road",
    SIDEWALK: "Sidewalk",
    VEGETATION: "Vegetation",
    VEHICLE: "Vehicle",
    WALL: "Wall",
    TRAFFIC_SIGN: "TrafficSign",
    SKY: "Sky",
    GROUND: "Ground",
    BRIDGE: "Bridge",
    RAIL_TRACK: "RailTrack",
    GUARD_RAIL: "GuardRail",
    TRAFFIC_LIGHT: "TrafficLight",
    STATIC: "Static",
    DYNAMIC: "Dynamic",
    WATER: "Water",
    TERRAIN: "Terrain",
}

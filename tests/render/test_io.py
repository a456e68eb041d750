import cv2
import numpy as np
import pytest

from sumodrive.render import labels
from sumodrive.render.io import (
    CARLA_DEPTH_MAX,
    colorize_seg,
    decode_depth_carla,
    encode_depth_carla,
    load_depth_npy,
    load_depth_png,
    load_rgb_png,
    load_seg_png,
    save_depth_npy,
    save_depth_png,
    save_rgb_png,
    save_seg_color_png,
    save_seg_png,
)

DEPTH_STEP_M = 1000.0 / CARLA_DEPTH_MAX  # 5.96e-5 m


def test_label_table():
    assert labels.CARLA_PALETTE.shape == (23, 3) and labels.CARLA_PALETTE.dtype == np.uint8
    assert len(labels.LABEL_NAMES) == 23 and sorted(labels.LABEL_NAMES) == list(range(23))
    assert labels.LABEL_NAMES[labels.ROAD] == "Road" and labels.LABEL_NAMES[13] == "Sky"
    assert labels.CARLA_PALETTE[labels.ROAD].tolist() == [128, 64, 128]
    assert labels.CARLA_PALETTE[labels.VEHICLE].tolist() == [0, 0, 142]
    assert labels.CARLA_PALETTE[labels.SKY].tolist() == [70, 130, 180]
    assert labels.CARLA_PALETTE[labels.ROAD_LINE].tolist() == [157, 234, 50]


def test_encode_depth_hand_values():
    depth = np.array([[0.0, 1000.0, np.inf, 5000.0], [-1.0, np.nan, 500.0, 1.0]], dtype=np.float32)
    enc = encode_depth_carla(depth)
    assert enc.shape == (2, 4, 3) and enc.dtype == np.uint8
    assert enc[0, 0].tolist() == [0, 0, 0]
    assert enc[0, 1].tolist() == [255, 255, 255]  # 2^24 - 1
    assert enc[0, 2].tolist() == [255, 255, 255]  # sky
    assert enc[0, 3].tolist() == [255, 255, 255]  # clipped
    assert enc[1, 0].tolist() == [0, 0, 0]
    assert enc[1, 1].tolist() == [255, 255, 255]
    # 500 m: round(0.5 * 16777215) = 8388608 = 0x800000 -> R 0, G 0, B 128.
    assert enc[1, 2].tolist() == [0, 0, 128]
    # 1 m: round(16777.215) = 16777 = 0x4189 -> R 0x89 = 137, G 0x41 = 65, B 0.
    assert enc[1, 3].tolist() == [137, 65, 0]
    dec = decode_depth_carla(enc)
    assert dec[1, 3] == pytest.approx(16777 / CARLA_DEPTH_MAX * 1000.0, rel=1e-7)


def test_depth_round_trip_within_one_step():
    rng = np.random.default_rng(0)
    depth = rng.uniform(0.0, 1000.0, (40, 50)).astype(np.float32)
    depth[0, :5] = [0.0, 1000.0, 0.1, 999.99, 2.0]
    dec = decode_depth_carla(encode_depth_carla(depth))
    assert dec.dtype == np.float32
    assert np.max(np.abs(dec.astype(np.float64) - depth)) <= DEPTH_STEP_M


def test_depth_png_channels_are_rgb_in_the_file(tmp_path):
    depth = np.full((3, 4), 1.0, dtype=np.float32)  # encodes to R 137, G 65, B 0
    path = tmp_path / "depth.png"
    save_depth_png(path, depth)
    raw_bgr = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    assert raw_bgr.shape == (3, 4, 3)
    assert raw_bgr[0, 0].tolist() == [0, 65, 137]  # cv2 reads B, G, R
    np.testing.assert_allclose(load_depth_png(path), decode_depth_carla(encode_depth_carla(depth)))


def test_depth_png_and_npy_round_trip(tmp_path):
    rng = np.random.default_rng(1)
    depth = rng.uniform(0.5, 1200.0, (30, 20)).astype(np.float32)
    depth[0, 0] = np.inf
    save_depth_png(tmp_path / "d.png", depth)
    back = load_depth_png(tmp_path / "d.png")
    expected = np.minimum(depth, 1000.0)
    assert np.max(np.abs(back.astype(np.float64) - expected)) <= DEPTH_STEP_M
    save_depth_npy(tmp_path / "d.npy", depth)
    np.testing.assert_array_equal(load_depth_npy(tmp_path / "d.npy"), depth)


def test_seg_png_round_trip_and_colour(tmp_path):
    seg = np.arange(23, dtype=np.uint8).repeat(2).reshape(2, 23)
    save_seg_png(tmp_path / "s.png", seg)
    raw = cv2.imread(str(tmp_path / "s.png"), cv2.IMREAD_UNCHANGED)
    assert raw.ndim == 2 and raw.dtype == np.uint8
    np.testing.assert_array_equal(load_seg_png(tmp_path / "s.png"), seg)
    save_seg_color_png(tmp_path / "c.png", seg)
    rgb = load_rgb_png(tmp_path / "c.png")
    np.testing.assert_array_equal(rgb, labels.CARLA_PALETTE[seg])
    np.testing.assert_array_equal(colorize_seg(seg), rgb)
    raw_bgr = cv2.imread(str(tmp_path / "c.png"), cv2.IMREAD_COLOR)
    road = np.argwhere(seg == labels.ROAD)[0]
    assert raw_bgr[road[0], road[1]].tolist() == [128, 64, 128][::-1]


def test_rgb_png_round_trip_keeps_channel_order(tmp_path):
    rgb = np.zeros((4, 5, 3), dtype=np.uint8)
    rgb[..., 0] = 200  # red
    rgb[1, 2] = (10, 20, 30)
    save_rgb_png(tmp_path / "x.png", rgb)
    np.testing.assert_array_equal(load_rgb_png(tmp_path / "x.png"), rgb)
    assert cv2.imread(str(tmp_path / "x.png"))[0, 0].tolist() == [0, 0, 200]


def test_writes_are_atomic_and_leave_no_temp_files(tmp_path):
    path = tmp_path / "s.png"
    save_seg_png(path, np.zeros((2, 2), dtype=np.uint8))
    save_seg_png(path, np.ones((2, 2), dtype=np.uint8))  # replaces in place
    np.testing.assert_array_equal(load_seg_png(path), np.ones((2, 2), dtype=np.uint8))
    with pytest.raises(ValueError):
        save_seg_png(tmp_path / "bad.png", np.full((2, 2), 23, dtype=np.uint8))
    with pytest.raises(ValueError):
        save_rgb_png(tmp_path / "bad.png", np.zeros((2, 2), dtype=np.uint8))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.png"]

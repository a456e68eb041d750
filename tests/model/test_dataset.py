"""The training dataset on a real tiny collection (real SUMO, expert and renderer)."""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.data.collect import CollectConfig, collect
from sumodrive.model.cilpp import IMAGENET_MEAN, IMAGENET_STD, normalise_images
from sumodrive.model.dataset import (
    N_BALANCE_BINS,
    STANDSTILL_MPS,
    DrivingDataset,
    NpyRows,
    balance_bin,
    cache_root,
    frame_masks,
    list_episodes,
    select_episodes,
    split_episodes,
    total_hours,
)
from sumodrive.model.masks import attention_target

# 180 frames, 90 per weather in episodes of 18 frames (5 per weather), 32 px cameras
IMAGE, GRID = (32, 32), (2, 2)


@pytest.fixture(scope="module")
def data(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("dataset") / "DATA"
    collect(CollectConfig("town01", "regular", ("ClearNoon", "HardRainNoon"), 0.005, out, seed=1, noise_injection=0.3,
                          image_size_px=32, max_episode_s=2.0, progress=False))  # fmt: skip
    return out


@pytest.fixture(scope="module")
def cached(data) -> DrivingDataset:
    return DrivingDataset(data, image_size=IMAGE, grid=GRID, with_masks=True, progress=False)


def test_sample_shapes_dtypes_and_values(data, cached):
    assert len(cached) == 180 and len(cached.episodes) == 10
    s = cached[17]
    assert s["images"].shape == (3, 3, 32, 32) and s["images"].dtype == torch.float32
    assert s["speed"].shape == () and s["command"].shape == (4,) and s["action"].shape == (2,)
    assert s["target"].shape == (3 * 2 * 2,) and s["masks"].shape == (3, 32, 32)
    assert all(s[k].dtype == torch.float32 for k in ("speed", "command", "action", "target", "masks"))
    assert s["command"].sum() == 1 and float(s["masks"].min()) >= 0 and float(s["masks"].max()) <= 1
    ep = cached.episodes[int(s["episode"])]
    row = pd.read_csv(ep.folder / "frames.csv").iloc[int(s["frame"])]
    assert s["speed"].item() == pytest.approx((row["speed_mps"] + 1) / 12)
    assert s["action"].tolist() == pytest.approx([row["steer"], row["acceleration"]])
    assert int(torch.argmax(s["command"])) + 1 == row["command"]
    # ImageNet normalisation of the stored pixels
    raw = cached.arrays(17)["images"]  # (K, H, W, 3) uint8
    mean, std = np.array(IMAGENET_MEAN), np.array(IMAGENET_STD)
    want = ((raw / 255.0 - mean) / std).transpose(0, 3, 1, 2)
    assert np.allclose(s["images"].numpy(), want, atol=1e-5)
    helper = normalise_images(torch.from_numpy(raw)[None])[0]  # the model's own preprocessing
    assert torch.allclose(s["images"], helper, atol=1e-6)


def test_targets_sum_to_one_where_masks_are_nonempty(cached, data):
    n_nonempty = 0
    for noisy in (False, True):
        ds = DrivingDataset(data, image_size=IMAGE, grid=GRID, noisy=noisy, progress=False)
        for i in range(0, len(ds), 7):
            t = ds[i]["target"]
            ep = ds.episodes[int(ds[i]["episode"])]
            _rgb, m, fm = frame_masks(ep, int(ds[i]["frame"]))
            masks = fm if noisy else m
            if masks.any():
                n_nonempty += 1
                assert t.sum().item() == pytest.approx(1.0, abs=1e-5)
            else:
                assert t.sum().item() == 0.0
            assert np.allclose(t.numpy(), attention_target(masks, GRID))
    assert n_nonempty > 10


def test_cache_gives_the_same_samples_as_decoding_pngs(data, cached):
    for noisy in (False, True):
        c = DrivingDataset(data, image_size=IMAGE, grid=GRID, noisy=noisy, with_masks=True, progress=False)
        p = DrivingDataset(data, image_size=IMAGE, grid=GRID, noisy=noisy, with_masks=True, source="png")
        for i in range(0, len(c), 11):
            a, b = c[i], p[i]
            assert a.keys() == b.keys()
            for k in a:
                assert torch.equal(a[k], b[k]), (noisy, i, k)
    clean, noisy = cached[40], DrivingDataset(data, image_size=IMAGE, grid=GRID, noisy=True, progress=False)[40]
    assert not torch.equal(clean["target"], noisy["target"])


def test_cache_layout_is_built_once_and_rebuilt_when_stale(data, cached):
    root = cache_root(data, IMAGE, GRID)
    assert root == data / "cache" / "32x32_2x2"
    ep = cached.episodes[0]
    folder = root / ep.name
    images = np.load(folder / "images.npy", mmap_mode="r")
    assert isinstance(images, np.memmap) and images.shape == (ep.frames, 3, 32, 32, 3) and images.dtype == np.uint8
    assert not list(root.glob(".tmp-*"))
    stamp = (folder / "images.npy").stat().st_mtime_ns
    DrivingDataset(data, image_size=IMAGE, grid=GRID, progress=False)
    assert (folder / "images.npy").stat().st_mtime_ns == stamp
    key = json.loads((folder / "cache.json").read_text())
    (folder / "cache.json").write_text(json.dumps({**key, "cache_version": -1}))
    dead = root / f".tmp-{ep.name}-4194303"  # a killed build's leftover (no such process)
    dead.mkdir()
    DrivingDataset(data, episodes=[ep], image_size=IMAGE, grid=GRID, progress=False)
    # rebuilt from the same inputs; a clean-only request rebuilds without the f(M) arrays
    assert json.loads((folder / "cache.json").read_text()) == {**key, "noisy": False}
    assert not (folder / "noisy_masks.npy").exists()
    assert not dead.exists() and not list(root.glob(".tmp-*"))
    # a noisy request then needs (and builds) them, and its cache still serves clean requests
    noisy = DrivingDataset(data, episodes=[ep], image_size=IMAGE, grid=GRID, noisy=True, progress=False)
    assert (folder / "noisy_masks.npy").exists() and json.loads((folder / "cache.json").read_text())["noisy"]
    stamp = (folder / "images.npy").stat().st_mtime_ns
    DrivingDataset(data, episodes=[ep], image_size=IMAGE, grid=GRID, progress=False)
    assert (folder / "images.npy").stat().st_mtime_ns == stamp
    assert len(noisy) > 0


def test_a_linked_episode_shares_the_cache_of_the_collection_it_links(data, cached, tmp_path):
    """A dataset whose episodes/<name> links an episode of another collection (a study cell's share)
    reads that episode as its own and its caches where the episode's files are: nothing is built
    in the linking dataset for it, and its samples are the collection's."""
    view = tmp_path / "VIEW"
    (view / "episodes").mkdir(parents=True)
    src = cached.episodes[3]
    (view / "episodes" / src.name).symlink_to(src.folder.resolve(), target_is_directory=True)
    eps = list_episodes(view)
    assert [e.name for e in eps] == [src.name] and eps[0].folder == view / "episodes" / src.name
    shared = cache_root(data, IMAGE, GRID) / src.name
    stamp = (shared / "images.npy").stat().st_mtime_ns
    ds = DrivingDataset(view, image_size=IMAGE, grid=GRID, with_masks=True, progress=False)
    assert not (view / "cache").exists() and (shared / "images.npy").stat().st_mtime_ns == stamp
    ref = DrivingDataset(data, episodes=[src], image_size=IMAGE, grid=GRID, with_masks=True, progress=False)
    assert len(ds) == len(ref) == src.frames
    for i in (0, src.frames // 2, src.frames - 1):
        a, b = ds[i], ref[i]
        assert all(torch.equal(a[k], b[k]) for k in a)
    # the label cache (pretraining, auxiliary heads) goes to the collection too
    labels = DrivingDataset(view, image_size=IMAGE, grid=GRID, with_labels=True, progress=False)
    assert labels[0]["seg"].shape == (3, 8, 8) and not (view / "cache").exists()
    assert (data / "cache" / "labels_8x8" / src.name / "seg.npy").is_file()


def test_other_resolution_resizes_by_area(data):
    ds = DrivingDataset(data, image_size=(16, 16), grid=(4, 4), with_masks=True, progress=False)
    s = ds[3]
    assert s["images"].shape == (3, 3, 16, 16) and s["masks"].shape == (3, 16, 16) and s["target"].shape == (48,)
    _rgb, m, _fm = frame_masks(ds.episodes[0], 3)
    # a 16 px mask pixel is the salient fraction of a 2x2 block of the 32 px mask
    want = m.reshape(3, 16, 2, 16, 2).mean(axis=(2, 4))
    assert np.abs(s["masks"].numpy() - want).max() <= 0.5 / 255 + 1e-6


def test_filters_hours_subsets_and_split(data):
    eps = list_episodes(data)
    assert total_hours(eps) == 180 / 36000
    wet = select_episodes(eps, weathers=("HardRainNoon",))
    assert len(wet) == 5 and {e.weather for e in wet} == {"HardRainNoon"}
    assert {e.weather for e in DrivingDataset(data, wet, IMAGE, GRID, progress=False).episodes} == {"HardRainNoon"}
    with pytest.raises(SumodriveError, match="no episode matches"):
        select_episodes(eps, weathers=("WetNoon",))
    with pytest.raises(SumodriveError, match="hold only"):
        select_episodes(eps, hours=1.0)
    longest = max(e.frames for e in eps)
    subsets = set()
    for hours in (0.001, 0.0022, 0.003):
        for seed in range(4):
            sub = select_episodes(eps, hours=hours, seed=seed)
            want = round(hours * 36000)
            got = sum(e.frames for e in sub)
            assert want <= got < want + longest
            assert sub == select_episodes(eps, hours=hours, seed=seed)
            subsets.add(tuple(e.name for e in sub))
    assert len(subsets) > 3
    train, val = split_episodes(eps, val_fraction=0.2, seed=0)
    assert len(val) == 2 and {e.name for e in train} | {e.name for e in val} == {e.name for e in eps}
    assert not {e.name for e in train} & {e.name for e in val}
    assert split_episodes(eps, 0.2, 0) == (train, val) and split_episodes(eps, 0.2, 1) != (train, val)


def test_frame_stride_moves_with_the_epoch(data):
    ds = DrivingDataset(data, image_size=IMAGE, grid=GRID, frame_stride=3, progress=False)
    seen = []
    for epoch in range(3):
        ds.set_epoch(epoch)
        frames = [(int(ds[i]["episode"]), int(ds[i]["frame"])) for i in range(len(ds))]
        assert all(f % 3 == epoch for _e, f in frames)
        seen += frames
    assert len(seen) == len(set(seen)) == 180


def test_standstill_frames_are_thinned_per_epoch_and_start_offs_are_kept(data):
    # make every 3rd frame a wait (standing, braking), every 3rd + 1 a start-off (standing,
    # accelerating) and the others moving (the fixture episodes may wait here and there)
    def edited(ds):
        ds._speed = ds._speed.copy()
        ds._action = ds._action.copy()
        ds._speed[0::3] = ds._speed[1::3] = 0.0
        ds._speed[2::3] = np.maximum(ds._speed[2::3], 2.0)
        ds._action[0::3, 1], ds._action[1::3, 1] = -1.0, 0.5
        return ds

    ds = edited(DrivingDataset(data, image_size=IMAGE, grid=GRID, standstill_keep=0.5, seed=3, progress=False))
    waiting = (ds._speed < STANDSTILL_MPS) & (ds._action[:, 1] <= 0.0)
    assert waiting.sum() == 60
    picks = []
    for epoch in range(2):
        ds.set_epoch(epoch)
        rows = ds._rows
        assert set(np.nonzero(~waiting)[0]) <= set(rows)  # every moving / starting frame is kept
        assert 15 <= waiting[rows].sum() <= 45  # about half of the 60 waits
        picks.append(tuple(rows))
    assert picks[0] != picks[1]  # a fresh draw each epoch
    again = edited(DrivingDataset(data, image_size=IMAGE, grid=GRID, standstill_keep=0.5, seed=3, progress=False))
    again.set_epoch(1)
    assert tuple(again._rows) == picks[1]  # seeded by (seed, epoch): the same draw when resumed
    with pytest.raises(SumodriveError, match="standstill_keep"):
        DrivingDataset(data, image_size=IMAGE, grid=GRID, standstill_keep=0.0, progress=False)


def _storage_read_bytes() -> int:
    line = next(x for x in Path("/proc/self/io").read_text().splitlines() if x.startswith("read_bytes:"))
    return int(line.split()[1])


def test_rows_are_read_without_readahead_and_agree_with_numpy(data, cached, tmp_path):
    ep = 3
    m = cached._map(ep)
    assert set(m) == {"images", "target", "masks"} and all(isinstance(r, NpyRows) for r in m.values())
    for name, rows in m.items():
        ref = np.load(cached.cache_dirs[ep] / f"{name}.npy")
        assert len(rows) == len(ref)
        for f in (0, len(ref) // 2, len(ref) - 1):
            got = rows[f]
            assert got.dtype == ref.dtype and got.shape == ref.shape[1:] and np.array_equal(got, ref[f])
            got[...] = 0  # a fresh writable array, not a view of anything shared
        assert np.array_equal(rows[1], ref[1])
        with pytest.raises(IndexError):
            rows[len(ref)]
    # one row read cold pulls that row from storage and not the readahead window around it
    big = tmp_path / "big.npy"
    np.save(big, np.arange(64 * 82944, dtype=np.uint8).reshape(64, 82944))
    fd = os.open(big, os.O_RDONLY)
    os.fsync(fd)
    os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED)
    os.close(fd)
    before = _storage_read_bytes()
    rows = NpyRows(big)  # its header too
    assert np.array_equal(rows[30], np.arange(30 * 82944, 31 * 82944, dtype=np.int64).astype(np.uint8))
    assert _storage_read_bytes() - before <= 82944 + 4 * 4096
    # a damaged cache file is refused naming it and the fix
    cut = tmp_path / "cut.npy"
    cut.write_bytes(big.read_bytes()[:-1000])
    with pytest.raises(SumodriveError, match=r"cut\.npy: row 63 is cut short .*delete"):
        NpyRows(cut)[63]
    assert np.array_equal(NpyRows(cut)[62], rows[62])
    (tmp_path / "x.npy").write_text("no array")
    with pytest.raises(SumodriveError, match="not a .npy file"):
        NpyRows(tmp_path / "x.npy")
    np.save(tmp_path / "f.npy", np.asfortranarray(np.zeros((4, 3))))
    with pytest.raises(SumodriveError, match="C-ordered"):
        NpyRows(tmp_path / "f.npy")


def test_loader_workers_give_the_same_batches(cached):
    batches = []
    for workers in (0, 1):
        dl = torch.utils.data.DataLoader(cached, batch_size=8, num_workers=workers)
        batches.append(next(iter(dl)))
    assert batches[0]["images"].shape == (8, 3, 3, 32, 32)
    assert all(torch.equal(batches[0][k], batches[1][k]) for k in batches[0])


def test_six_command_setting_and_bad_arguments(data):
    ds = DrivingDataset(data, image_size=IMAGE, grid=GRID, n_commands=6, progress=False)
    assert ds[0]["command"].shape == (6,)
    with pytest.raises(SumodriveError, match="n_commands"):
        DrivingDataset(data, image_size=IMAGE, grid=GRID, n_commands=5, progress=False)
    with pytest.raises(SumodriveError, match="not a collection"):
        DrivingDataset(data / "nope", image_size=IMAGE, grid=GRID)


def test_masks_figure_command(data, tmp_path):
    import subprocess
    import sys

    import cv2

    from sumodrive.model.maskfig import CELL_PX, GAP_PX, HEADER_PX, LABEL_PX

    ep = list_episodes(data)[0]
    out = tmp_path / "fig.png"
    cli = [sys.executable, "-m", "sumodrive", "masks", str(data)]
    r = subprocess.run(
        [*cli, "--frame", f"{ep.name}:2", "--out", str(out), "--step", "5"], capture_output=True, text=True
    )
    assert r.returncode == 0, r.stderr
    fig = cv2.imread(str(out))[:, :, ::-1]
    rows = len(range(2, ep.frames, 5)[:3])
    bar = r.stderr.splitlines()[-1]  # the progress bar's last state (text mode reads its CRs as new lines)
    assert bar.startswith("masks: 100%|") and f"| {rows}/{rows} [" in bar, r.stderr
    assert fig.shape == (HEADER_PX + rows * (CELL_PX + GAP_PX) + GAP_PX, LABEL_PX + 3 * CELL_PX + 4 * GAP_PX, 3)
    # the M cell of the first row is the central camera's mask, enlarged
    _rgb, m, _fm = frame_masks(ep, 2)
    x = LABEL_PX + GAP_PX + CELL_PX + GAP_PX
    cell = fig[HEADER_PX : HEADER_PX + CELL_PX, x : x + CELL_PX, 0]
    want = cv2.resize(m[1].astype(np.uint8) * 255, (CELL_PX, CELL_PX), interpolation=cv2.INTER_NEAREST)
    assert np.array_equal(cell, want) and want.any()
    for frame, words in (
        ("nope", "EPISODE:FRAME"),
        (f"{ep.name}:999", "has frames"),
        (f"{ep.name}:{ep.frames - 1}", "there are 1 rows, not 3"),
        ("x_e0:1", "no complete episode"),
    ):
        r = subprocess.run([*cli, "--frame", frame, "--out", str(out)], capture_output=True, text=True)
        err = r.stderr.strip().splitlines()
        assert r.returncode == 2 and len(err) == 1 and words in err[0], r.stderr


def test_balanced_bins_give_every_speed_and_acceleration_bin_its_share(data):
    ds = DrivingDataset(data, image_size=IMAGE, grid=GRID, seed=3, progress=False, balance_bins=True)
    ds._speed = np.linspace(0.0, 9.0, len(ds._speed), dtype=np.float32) ** 2 / 9.0  # mostly slow frames
    ds._action = ds._action.copy()
    ds._action[:, 1] = np.where(np.arange(len(ds._speed)) % 5 == 0, 0.5, -0.5)  # one in five accelerates
    bins = balance_bin(ds._speed, ds._action[:, 1])
    raw = np.bincount(bins, minlength=N_BALANCE_BINS) / len(bins)
    assert raw.max() > 3 * raw.min() > 0  # the frames themselves are far from balanced
    ds.set_epoch(0)
    drawn = np.bincount(bins[ds._rows], minlength=N_BALANCE_BINS) / len(ds._rows)
    # as many frames as before; each bin near 1/8 (180 draws: a few points of noise), far nearer than raw
    assert len(ds._rows) == len(bins) and np.abs(drawn - 1 / N_BALANCE_BINS).max() < 0.09
    assert np.abs(drawn - 1 / N_BALANCE_BINS).max() < 0.5 * np.abs(raw - 1 / N_BALANCE_BINS).max()
    first = tuple(ds._rows)
    ds.set_epoch(1)
    assert tuple(ds._rows) != first
    ds.set_epoch(0)
    assert tuple(ds._rows) == first  # seeded by (seed, epoch)
    assert balance_bin(np.array([0.2, 0.2, 4.0, 7.0]), np.array([0.0, 0.3, -1.0, 1.0])).tolist() == [0, 1, 4, 7]


@pytest.mark.parametrize(("edit", "message"), [
    (lambda t: t.replace("acceleration", "acceleration", 1), None),  # untouched: reads
    (lambda t: _set_field(t, 3, "steer", "nan"), "line 4 has nan in column steer, not a finite number"),
    (lambda t: _set_field(t, 2, "acceleration", "inf"), "line 3 has inf in column acceleration"),
    (lambda t: _set_field(t, 5, "speed_mps", "fast"), "line 6 has 'fast' in column speed_mps"),
    (lambda t: "\n".join([*t.splitlines()[:4], t.splitlines()[4].rsplit(",", 9)[0], *t.splitlines()[5:]]) + "\n",
     "line 5 has nan in column acceleration"),
    (lambda t: "", "cannot be read (No columns to parse from file)"),
])  # fmt: skip
def test_a_damaged_frames_table_is_refused_naming_the_file_and_line(data, tmp_path, edit, message, capsys):
    """NaN/inf labels, a word where a number belongs, a short row or an empty file: the dataset
    (and ``train``, in one error line, writing nothing) refuses, naming the file and line."""
    import shutil

    from sumodrive.harness.cli import main

    copy = tmp_path / "data"
    shutil.copytree(data, copy)
    ep = sorted(p for p in (copy / "episodes").iterdir() if p.is_dir())[1]
    table = ep / "frames.csv"
    table.write_text(edit(table.read_text()))
    if message is None:
        DrivingDataset(copy, image_size=IMAGE, grid=GRID, source="png", progress=False)
        return
    with pytest.raises(SumodriveError, match=r"frames\.csv.*" + message.replace("(", r"\(").replace(")", r"\)")):
        DrivingDataset(copy, image_size=IMAGE, grid=GRID, source="png", progress=False)
    out = tmp_path / "run"
    assert main(["train", "--data", str(copy), "--preset", "cpu", "--epochs", "1", "--out", str(out),
                 "--no-progress"]) == 2  # fmt: skip
    err = capsys.readouterr().err
    assert err.count("error:") == 1 and str(table) in err and "Traceback" not in err
    assert not (out / "best.pt").exists()


def _set_field(text: str, row: int, column: str, value: str) -> str:
    lines = text.splitlines()
    header = lines[0].split(",")
    fields = lines[row].split(",")
    fields[header.index(column)] = value
    lines[row] = ",".join(fields)
    return "\n".join(lines) + "\n"

"""The photometric augmentation on real recorded frames: seeded per (seed, epoch, episode, frame,
camera), photometric only, applied to training samples and never to validation."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest
import torch

from sumodrive.model.augment import PhotometricAugment, draw_seed
from sumodrive.model.dataset import DrivingDataset, list_episodes, read_frame_pngs


@pytest.fixture(scope="module")
def data(tmp_path_factory, collect_tiny) -> Path:
    return collect_tiny(tmp_path_factory.mktemp("augment") / "DATA")


def test_draws_are_seeded_per_epoch_sample_and_camera(data):
    ep = list_episodes(data)[0]
    rgb, _, _ = read_frame_pngs(ep, 5)
    aug = PhotometricAugment(seed=3)
    a = aug(rgb, 0, ep.name, 5)
    assert a.shape == rgb.shape and a.dtype == np.uint8
    assert np.array_equal(a, PhotometricAugment(seed=3)(rgb, 0, ep.name, 5))  # a fresh object draws the same
    assert np.array_equal(a, pickle.loads(pickle.dumps(aug))(rgb, 0, ep.name, 5))  # as in a loader worker
    # across 20 epochs the draws differ, per camera too, and the image changes at least sometimes
    outs = [aug(rgb, e, ep.name, 5) for e in range(20)]
    assert len({o.tobytes() for o in outs}) == 20
    changed = [not np.array_equal(o[k], rgb[k]) for o in outs for k in range(3)]
    assert sum(changed) >= 45
    assert draw_seed(3, 0, ep.name, 5, 0) != draw_seed(3, 0, ep.name, 5, 1) != draw_seed(3, 0, ep.name, 6, 1)
    assert draw_seed(3, 0, ep.name, 5, 0) != draw_seed(4, 0, ep.name, 5, 0)


def test_changes_are_photometric_and_bounded(data):
    ep = list_episodes(data)[0]
    rgb, seg, _ = read_frame_pngs(ep, 12)
    aug = PhotometricAugment(seed=0)
    diffs = []
    for e in range(30):
        out = aug(rgb, e, ep.name, 12).astype(np.float32)
        # the geometry stays: the edges of the picture are where they were (correlation of gradients)
        for k in range(3):
            g0 = np.abs(np.diff(rgb[k].astype(np.float32).mean(-1), axis=1)).ravel()
            g1 = np.abs(np.diff(out[k].mean(-1), axis=1)).ravel()
            diffs.append(np.corrcoef(g0, g1)[0, 1])
    assert np.median(diffs) > 0.6
    # the mean brightness moves both ways across draws
    means = [aug(rgb, e, ep.name, 12).mean() for e in range(30)]
    assert min(means) < rgb.mean() - 5 and max(means) > rgb.mean() + 5


def test_dataset_augments_training_samples_only(data):
    eps = list_episodes(data)
    plain = DrivingDataset(data, eps, image_size=(48, 48), grid=(3, 3), progress=False)
    train = DrivingDataset(data, eps, image_size=(48, 48), grid=(3, 3), progress=False, augment=PhotometricAugment(0))
    train.set_epoch(1)
    x, y = plain[7], train[7]
    assert not torch.equal(x["images"], y["images"])
    for k in ("action", "target", "speed", "command"):
        assert torch.equal(x[k], y[k])
    again = DrivingDataset(data, eps, image_size=(48, 48), grid=(3, 3), progress=False, augment=PhotometricAugment(0))
    again.set_epoch(1)
    assert torch.equal(again[7]["images"], y["images"])  # deterministic per (seed, epoch, sample)
    again.set_epoch(2)
    assert not torch.equal(again[7]["images"], y["images"])

"""`sumodrive pretrain` on a real tiny collection: the labels are the renderer's, losses fall, the
backbone it writes is what `train --backbone-weights` reads, resume gives the same weights, auxiliary
heads in imitation, and the refusals (test weathers, damaged or foreign folders, other widths)."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from sumodrive.harness.cli import main
from sumodrive.harness.core.dataformat import read_frame_images
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.data.collect import CollectConfig, collect
from sumodrive.model.checkpoint import read_checkpoint
from sumodrive.model.cilpp import CILpp
from sumodrive.model.dataset import DrivingDataset, list_episodes
from sumodrive.model.dense import DEPTH_MAX_M, frame_labels
from sumodrive.model.pretrain import PretrainConfig, pretrain
from sumodrive.model.resnet import load_torchvision_state_dict
from sumodrive.model.train import TrainConfig, train

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def data(tmp_path_factory, collect_tiny) -> Path:
    return collect_tiny(tmp_path_factory.mktemp("pretrain") / "DATA")


def _cfg(data, out, preset, **kw) -> PretrainConfig:
    base = dict(data=(data,), out=out, preset=preset, epochs=3, lr=3e-3, batch_size=8, frame_stride=1,
                standstill_keep=1.0, val_fraction=0.34, progress=False)  # fmt: skip
    return PretrainConfig(**{**base, **kw})


@pytest.fixture(scope="module")
def run(data, tmp_path_factory, tiny_preset):
    out = tmp_path_factory.mktemp("pt") / "run"
    return out, pretrain(_cfg(data, out, tiny_preset))


def test_labels_are_the_renderers_segmentation_and_depth(data, tiny_preset):
    ep = list_episodes(data)[0]
    _, seg, depth = read_frame_images(ep.folder, 10)
    s, d = frame_labels(ep.folder, 10, (12, 12))
    assert s.shape == (3, 12, 12) and s.dtype == np.uint8 and d.shape == (3, 12, 12)
    # nearest-neighbour labels are labels the camera saw; log depth within the clip
    for k in range(3):
        assert set(np.unique(s[k])) <= set(np.unique(seg[k]))
    assert np.all(d >= 0) and np.all(d <= np.log(DEPTH_MAX_M) + 1e-5)
    ds = DrivingDataset(data, [ep], image_size=(48, 48), grid=(3, 3), with_labels=True, progress=False)
    sample = ds[10]
    assert sample["seg"].shape == (3, 12, 12) and sample["depth"].shape == (3, 12, 12)
    assert np.array_equal(sample["seg"].numpy(), s) and np.allclose(sample["depth"].numpy(), d, atol=5e-3)


def test_pretraining_lowers_its_losses_and_writes_torchvision_backbone_weights(run, tiny_preset):
    out, meta = run
    rows = [line.split(",") for line in (out / "metrics.csv").read_text().splitlines()]
    head, first, last = rows[0], dict(zip(rows[0], rows[1], strict=True)), dict(zip(rows[0], rows[-1], strict=True))
    assert head[0] == "epoch" and len(rows) == 4
    assert float(last["train_seg_ce"]) < 0.8 * float(first["train_seg_ce"])
    assert float(last["train_depth_l1"]) < float(first["train_depth_l1"])
    assert float(last["val_pixel_acc"]) > 0.3
    assert meta["weathers_used"] == ["ClearNoon"] and meta["towns_used"] == ["town01"]
    assert meta["allow_test_weather"] is False and meta["epochs_done"] == 3
    sd = torch.load(out / "backbone.pt", weights_only=True)
    assert all(isinstance(v, torch.Tensor) for v in sd.values())
    assert "conv1.weight" in sd and "layer3.1.bn2.running_var" in sd
    model = CILpp(tiny_preset.model)
    load_torchvision_state_dict(model.backbone, out / "backbone.pt")
    assert torch.equal(model.backbone.conv1.weight, sd["conv1.weight"])
    assert json.loads((out / "pretrain.json").read_text())["backbone_sha256"] == meta["backbone_sha256"]


def test_resume_gives_the_same_backbone_as_one_run(run, data, tmp_path, tiny_preset):
    out, _ = run
    part = tmp_path / "part"
    # two epochs, then the third on resume: the cosine schedule is the same (it depends on --epochs)
    cfg = _cfg(data, part, tiny_preset)
    import sumodrive.model.pretrain as mp

    real = mp.pretrain

    class Stop(Exception):
        pass

    calls = {"n": 0}
    orig_save = mp._save

    def save_then_stop(path, obj):
        orig_save(path, obj)
        if path.name == "last.pt":
            calls["n"] += 1
            if calls["n"] == 2:
                raise Stop

    mp._save = save_then_stop
    try:
        with pytest.raises(Stop):
            real(cfg)
    finally:
        mp._save = orig_save
    meta = real(cfg)
    assert meta["epochs_done"] == 3
    a = torch.load(out / "backbone.pt", weights_only=True)
    b = torch.load(part / "backbone.pt", weights_only=True)
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    assert (out / "metrics.csv").read_text().splitlines()[1:] != []


def test_train_starts_from_the_pretrained_backbone_and_aux_heads_train_and_resume(run, data, tmp_path, tiny_preset):
    out, meta = run
    preset = replace(tiny_preset, augment=True, aux_weight=0.5)
    cfg = TrainConfig(data=data, out=tmp_path / "t", preset=preset, method="att-loss", epochs=2, seed=0,
                      val_fraction=0.34, progress=False, backbone_weights=out / "backbone.pt")  # fmt: skip
    res = train(cfg)
    last = read_checkpoint(res.last)
    assert "aux_heads" in last.extra_state and "optimizer" in last.extra_state
    assert last.meta["backbone_weights_sha256"] == meta["backbone_sha256"]
    assert last.meta["preset"]["augment"] is True and last.meta["preset"]["aux_weight"] == 0.5
    assert last.meta["augment"]["library"] == "albumentations"
    best = read_checkpoint(res.best)
    assert "aux_heads" not in best.extra_state  # a policy file carries no training-only heads
    # resume one more epoch from last.pt: the heads come back too
    res3 = train(replace(cfg, epochs=3))
    assert res3.start_epoch == 2
    assert not torch.equal(read_checkpoint(res3.last).extra_state["aux_heads"]["seg.weight"],
                           last.extra_state["aux_heads"]["seg.weight"])  # fmt: skip
    # the policy is a plain CIL++ without the heads
    CILpp(best.config).load_state_dict(best.state_dict)


def test_refusals_are_one_line_and_write_nothing(run, data, tmp_path, tiny_preset, capsys):
    out, _ = run
    before = {p: p.read_bytes() for p in out.iterdir() if p.is_file()}
    # other options in the same folder
    with pytest.raises(SumodriveError, match="other options"):
        pretrain(_cfg(data, out, tiny_preset, lr=1e-4))
    # a folder that is not a pretraining
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "summary.csv").write_text("kept\n")
    assert main(["pretrain", "--data", str(data), "--out", str(foreign), "--no-progress"]) == 2
    assert (foreign / "summary.csv").read_text() == "kept\n" and len(list(foreign.iterdir())) == 1
    # an empty or damaged collection folder
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["pretrain", "--data", str(empty), "--out", str(tmp_path / "o1"), "--no-progress"]) == 2
    damaged = tmp_path / "damaged"
    damaged.mkdir()
    (damaged / "manifest.json").write_text("{not json")
    assert main(["pretrain", "--data", str(damaged), "--out", str(tmp_path / "o2"), "--no-progress"]) == 2
    assert main(["pretrain", "--data", str(data), "--towns", "town02", "--out", str(tmp_path / "o3"),
                 "--no-progress"]) == 2  # fmt: skip
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 4 and all(line.startswith("error: ") for line in err), err
    assert "not empty" in err[0] and "town02" in err[3]
    assert not (tmp_path / "o1").exists() or not any((tmp_path / "o1").iterdir())
    assert {p: p.read_bytes() for p in out.iterdir() if p.is_file()} == before
    # a backbone of another width: one line naming both
    wide = replace(tiny_preset, model=replace(tiny_preset.model, backbone_width=16))
    with pytest.raises(SumodriveError, match=r"width 8 .*conv1.weight \(8, 3, 7, 7\).*width 16.*\(16, 3, 7, 7\)"):
        train(TrainConfig(data=data, out=tmp_path / "w", preset=wide, epochs=1, progress=False,
                          backbone_weights=out / "backbone.pt"))  # fmt: skip
    assert not (tmp_path / "w" / "last.pt").exists()
    # a pretraining folder stands for its backbone.pt; an empty or damaged one is one line
    for folder, words in ((empty, "is not a pretraining folder"), (damaged, "is not a pretraining folder")):
        assert main(["train", "--data", str(data), "--out", str(tmp_path / "t9"), "--backbone-weights", str(folder),
                     "--no-progress"]) == 2  # fmt: skip
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and words in err[0] and "run sumodrive pretrain" in err[0], err
    broken = tmp_path / "broken.pt"
    broken.write_bytes((out / "backbone.pt").read_bytes()[:1000])
    assert main(["train", "--data", str(data), "--out", str(tmp_path / "t9"), "--backbone-weights", str(broken),
                 "--no-progress"]) == 2  # fmt: skip
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not a readable torch weights file" in err[0], err
    assert not (tmp_path / "t9" / "last.pt").exists()
    assert main(["train", "--data", str(data), "--out", str(tmp_path / "t10"), "--backbone-weights", str(out),
                 "--epochs", "1", "--no-progress", "--device", "cpu", "--preset", "cpu", "--frame-stride", "9"]) == 2
    err = capsys.readouterr().err  # the cpu preset's width 16 against the tiny pretraining's width 8
    assert "width 8" in err and "width 16" in err and err.count("error:") == 1


def test_test_weathers_are_refused_for_learning_unless_allowed(data, tmp_path, tiny_preset, capsys):
    wet = tmp_path / "WET"
    assert main(["collect", "--weathers", "WetSunset", "--hours", "0.001", "--out", str(wet), "--no-progress"]) == 2
    assert "WetSunset (a test weather)" in capsys.readouterr().err and not (wet / "episodes").exists()
    collect(CollectConfig(town="town01", density="regular", weathers=("MidRainSunset",), hours=0.001, out=wet, seed=1,
                          image_size_px=48, max_episode_s=3.6, progress=False, allow_test_weather=True))  # fmt: skip
    assert json.loads((wet / "manifest.json").read_text())["non_training_weathers"] == ["MidRainSunset"]
    with pytest.raises(SumodriveError, match="MidRainSunset \\(a validation weather\\)"):
        train(TrainConfig(data=wet, out=tmp_path / "t", preset=tiny_preset, epochs=1, progress=False))
    with pytest.raises(SumodriveError, match="MidRainSunset \\(a validation weather\\)"):
        pretrain(_cfg(wet, tmp_path / "p", tiny_preset, epochs=1))
    res = train(TrainConfig(data=wet, out=tmp_path / "t2", preset=tiny_preset, epochs=1, progress=False,
                            allow_test_weather=True))  # fmt: skip
    assert read_checkpoint(res.best).meta["allow_test_weather"] is True
    meta = pretrain(_cfg(wet, tmp_path / "p2", tiny_preset, epochs=1, allow_test_weather=True, val_fraction=0.0))
    assert meta["allow_test_weather"] is True and meta["weathers_used"] == ["MidRainSunset"]

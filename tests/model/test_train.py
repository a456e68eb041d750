"""`sumodrive train` on a real tiny collection: losses fall, outputs, resume, determinism, refusals."""

from __future__ import annotations

import csv
import json
import shutil
from dataclasses import replace
from pathlib import Path

import pytest
import torch

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.model.checkpoint import read_checkpoint
from sumodrive.model.train import METRIC_COLUMNS, TrainConfig, train
from sumodrive.render.version import APPEARANCE_VERSION

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def data(tmp_path_factory, collect_tiny) -> Path:
    return collect_tiny(tmp_path_factory.mktemp("train") / "DATA")


@pytest.fixture(scope="module")
def cfg(tiny_preset):
    """``cfg(data, out, **kw)``: the training configuration of these tests (tiny preset, att-loss)."""

    def make(data: Path, out: Path, **kw) -> TrainConfig:
        base = dict(data=data, out=out, preset=tiny_preset, method="att-loss", epochs=3, seed=0, val_fraction=0.34,
                    progress=False)  # fmt: skip
        return TrainConfig(**{**base, **kw})

    return make


def _rows(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


@pytest.fixture(scope="module")
def run3(data, tmp_path_factory, cfg):
    """A fresh 3-epoch att-loss run."""
    out = tmp_path_factory.mktemp("run3")
    return train(cfg(data, out))


def test_att_loss_training_lowers_both_losses_and_writes_outputs(run3):
    rows = _rows(run3.metrics)
    assert list(rows[0]) == list(METRIC_COLUMNS)
    assert [int(r["epoch"]) for r in rows] == [0, 1, 2]
    first, last = rows[0], rows[-1]
    assert float(last["train_action_loss"]) < float(first["train_action_loss"])
    assert float(last["train_attention_loss"]) < 0.7 * float(first["train_attention_loss"])
    assert all(float(r["samples_per_s"]) > 0 and float(r["wall_s"]) > 0 for r in rows)
    # the epoch's wall time splits into optimiser steps, waiting for batches and validation
    for r in rows:
        parts = float(r["steps_s"]) + float(r["data_s"]) + float(r["val_s"])
        assert float(r["steps_s"]) > 0 and float(r["data_s"]) >= 0 and float(r["val_s"]) > 0
        assert parts <= float(r["wall_s"]) + 1e-3 and parts > 0.8 * float(r["wall_s"])
    assert all(float(r["val_action_loss"]) >= 0 for r in rows)  # a validation episode exists
    assert run3.best.is_file() and run3.last.is_file()
    assert any(p.name.startswith("events.out.tfevents") for p in (run3.out / "tb").iterdir())
    assert not list(run3.out.glob(".*tmp"))


def test_checkpoint_meta_records_the_run(run3, data):
    contents = read_checkpoint(run3.best)
    meta = contents.meta
    assert meta["method"] == "att-loss" and meta["att_weight"] == 10.0 and meta["seed"] == 0
    assert meta["appearance_version"] == APPEARANCE_VERSION
    assert meta["preprocessing"]["render_size_px"] == [48, 48] and meta["preprocessing"]["image_size"] == [48, 48]
    assert meta["preprocessing"]["n_commands"] == 4 and meta["command_codes"] == [1, 2, 3, 4]
    assert meta["weathers_used"] == ["ClearNoon"] and meta["hours_used"] == pytest.approx(0.003)
    import hashlib

    # the dataset's identity: its manifest less the commits that collected it
    manifest = json.loads((data / "manifest.json").read_text())
    assert manifest["code_versions"]
    rest = {k: v for k, v in manifest.items() if k != "code_versions"}
    assert meta["dataset_sha256"] == hashlib.sha256(json.dumps(rest, sort_keys=True, separators=(",", ":")).encode()
                                                    ).hexdigest()  # fmt: skip
    assert meta["git_commit"] and meta["device"] == "cpu"
    assert contents.config.image_size == (48, 48) and contents.config.mask_mode == "none"
    assert "optimizer" in read_checkpoint(run3.last).extra_state  # last.pt can resume
    assert "optimizer" not in contents.extra_state
    # best.pt is the epoch with the lowest validation objective of metrics.csv
    rows = _rows(run3.metrics)
    objective = [float(r["val_action_loss"]) + 10.0 * float(r["val_attention_loss"]) for r in rows]
    assert meta["epoch"] == min(range(len(rows)), key=objective.__getitem__)


def _weights(path: Path) -> dict:
    return read_checkpoint(path).state_dict


def test_resume_continues_and_gives_the_same_weights_as_one_run(run3, data, tmp_path, cfg):
    out = tmp_path / "resumed"
    first = train(cfg(data, out, epochs=2))
    assert first.start_epoch == 0
    second = train(cfg(data, out, epochs=3))
    assert second.start_epoch == 2
    assert [int(r["epoch"]) for r in _rows(out / "metrics.csv")] == [0, 1, 2]
    a, b = _weights(out / "last.pt"), _weights(run3.last)
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    assert read_checkpoint(out / "last.pt").meta["epoch"] == 2
    again = train(cfg(data, out, epochs=3))  # nothing left to do
    assert again.start_epoch == 3 and len(_rows(out / "metrics.csv")) == 3


def test_same_seed_same_weights_other_seed_other_weights(data, tmp_path, cfg):
    a = train(cfg(data, tmp_path / "a", epochs=1, method="cilpp"))
    b = train(cfg(data, tmp_path / "b", epochs=1, method="cilpp"))
    c = train(cfg(data, tmp_path / "c", epochs=1, method="cilpp", seed=1))
    wa, wb, wc = _weights(a.last), _weights(b.last), _weights(c.last)
    assert all(torch.equal(wa[k], wb[k]) for k in wa)
    assert not all(torch.equal(wa[k], wc[k]) for k in wa)
    if not torch.cuda.is_available():  # --device auto is the CPU here: the same run
        d = train(cfg(data, tmp_path / "d", epochs=1, method="cilpp", device="auto"))
        assert all(torch.equal(wa[k], v) for k, v in _weights(d.last).items())
    with pytest.raises(SumodriveError, match="--device must be"):
        cfg(data, tmp_path / "e", device="gpu")


def test_a_different_configuration_in_the_same_out_is_refused(run3, data, cfg):
    with pytest.raises(SumodriveError, match="another configuration.*method"):
        train(cfg(data, run3.out, method="cilpp", epochs=4))


def test_data_of_another_appearance_version_is_refused_unless_allowed(data, tmp_path, cfg):
    other = tmp_path / "OTHER"
    shutil.copytree(data / "episodes", other / "episodes")
    manifest = json.loads((data / "manifest.json").read_text())
    manifest["appearance_version"] = APPEARANCE_VERSION + 1
    (other / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(SumodriveError, match="appearance version") as err:
        train(cfg(other, tmp_path / "run", epochs=1))
    assert "\n" not in str(err.value)
    res = train(cfg(other, tmp_path / "run", epochs=1, allow_appearance_mismatch=True))
    assert read_checkpoint(res.best).meta["appearance_version"] == APPEARANCE_VERSION + 1


def test_bad_options_are_one_line_errors(data, tmp_path, capsys):
    from sumodrive.harness.cli import main

    assert main(["train", "--data", str(tmp_path / "missing"), "--out", str(tmp_path / "o")]) == 2
    assert main(["train", "--data", str(data), "--out", str(tmp_path / "o"), "--weathers", "Nowhere"]) == 2
    assert main(["train", "--data", str(data), "--method", "cilpp", "--mask-predictor", str(data / "manifest.json"),
                 "--out", str(tmp_path / "o")]) == 2  # fmt: skip
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 3 and all(line.startswith("error: ") for line in err)


def test_an_hours_subset_without_validation_episodes(data, tmp_path, cfg):
    res = train(cfg(data, tmp_path / "sub", epochs=1, hours=0.002, weathers=("ClearNoon",), val_fraction=0.0))
    meta = read_checkpoint(res.best).meta
    assert meta["hours"] == 0.002 and meta["hours_used"] == pytest.approx(0.002)
    assert len(meta["train_episodes"]) == 2 and meta["val_episodes"] == []
    row = _rows(res.metrics)[0]
    assert row["val_action_loss"] == "nan" and float(row["train_action_loss"]) > 0
    assert meta["val_objective"] == pytest.approx(
        float(row["train_action_loss"]) + 10 * float(row["train_attention_loss"]), rel=1e-4
    )


def test_frame_stride_epochs_of_different_lengths(data, tmp_path, cfg, tiny_preset):
    """With a frame stride each epoch trains on other frames; 36-frame episodes with stride 5 give
    8 frames in even epochs and 7 in odd ones, and both epochs run."""
    preset = replace(tiny_preset, frame_stride=5)
    res = train(cfg(data, tmp_path / "strided", preset=preset, epochs=2))
    rows = _rows(tmp_path / "strided" / "metrics.csv")
    assert [int(r["epoch"]) for r in rows] == [0, 1]
    assert res is not None


def test_bf16_channels_last_path_trains_like_fp32_and_is_recorded(data, tmp_path, cfg, tiny_preset, run3):
    """The bf16 autocast + channels-last path: a 3-epoch run lowers its losses about as fp32 does,
    is deterministic, records its precision (an fp32 run's record has no such keys, so fp32 runs
    stored before the option resume), and its checkpoint drives in fp32."""
    from sumodrive.model.agent import load_policy_agent

    preset = replace(tiny_preset, precision="bf16", channels_last=True)
    a = train(cfg(data, tmp_path / "bf16", preset=preset))
    b = train(cfg(data, tmp_path / "bf16b", preset=preset, epochs=1))
    rows, fp32 = _rows(a.metrics), _rows(run3.metrics)
    assert float(rows[-1]["train_action_loss"]) < float(rows[0]["train_action_loss"])
    assert float(rows[-1]["val_action_loss"]) == pytest.approx(float(fp32[-1]["val_action_loss"]), rel=0.25)
    assert _rows(b.metrics)[0]["train_action_loss"] == rows[0]["train_action_loss"]
    meta = read_checkpoint(a.best).meta
    assert meta["preset"]["precision"] == "bf16" and meta["preset"]["channels_last"] is True
    assert "precision" not in read_checkpoint(run3.best).meta["preset"]
    agent = load_policy_agent(a.best)
    assert agent.config.n_commands >= 4
    with pytest.raises(ValueError, match="precision"):
        replace(tiny_preset, precision="fp16")
    # the cpu preset's (and so the tiny one's) attention core in fp32 is recorded; the whole block,
    # the setting of every run stored before the option, is left out, so that those runs resume
    from sumodrive.model.train import _preset_dict

    assert meta["preset"]["attention_fp32"] == "core"
    assert "attention_fp32" not in _preset_dict(replace(preset, attention_fp32="block"))


def test_attention_core_fp32_is_an_option_recorded_and_set_on_the_network(data, tmp_path, cfg, tiny_preset):
    """``attention_fp32="core"``: the run records it, the network it trains has the projections out
    of fp32, its losses fall like the whole-block run's, and a bad value is refused."""
    from sumodrive.model.cilpp import CILpp, SelfAttention
    from sumodrive.model.train import prepare_for_training

    preset = replace(tiny_preset, precision="bf16", channels_last=True, attention_fp32="core")
    net = prepare_for_training(CILpp(preset.model), preset)
    assert all(not m.fp32_projections for m in net.modules() if isinstance(m, SelfAttention))
    res = train(cfg(data, tmp_path / "core", preset=preset, epochs=2))
    rows = _rows(res.metrics)
    assert float(rows[-1]["train_action_loss"]) < float(rows[0]["train_action_loss"])
    assert read_checkpoint(res.best).meta["preset"]["attention_fp32"] == "core"
    with pytest.raises(ValueError, match="attention_fp32"):
        replace(tiny_preset, attention_fp32="half")


def test_speed_head_and_balanced_bins_train_record_and_drive(data, tmp_path, cfg, tiny_preset):
    """The inertia remedies as training options: a run with the CILRS speed loss and balanced bins
    records both, stores the speed head, lowers its losses, and its checkpoint drives (the head
    is not used at inference)."""
    from sumodrive.model.agent import load_policy_agent

    preset = replace(tiny_preset, speed_loss_weight=0.1, balance_bins=True)
    res = train(cfg(data, tmp_path / "speed", preset=preset, epochs=2))
    contents = read_checkpoint(res.best)
    assert contents.meta["preset"]["speed_loss_weight"] == 0.1 and contents.meta["preset"]["balance_bins"] is True
    assert contents.config.speed_head and any(k.startswith("speed_head.") for k in contents.state_dict)
    rows = _rows(res.metrics)
    assert float(rows[-1]["train_action_loss"]) < float(rows[0]["train_action_loss"])
    assert load_policy_agent(res.best).config.speed_head


def test_init_from_warm_starts_the_whole_network_and_is_recorded(run3, data, tmp_path, cfg, tiny_preset):
    from sumodrive.model.train import file_sha256

    warm = train(cfg(data, tmp_path / "warm", epochs=1, init_from=run3.best))
    cold = train(cfg(data, tmp_path / "cold", epochs=1))
    meta = read_checkpoint(warm.last).meta
    assert meta["init_from_sha256"] == file_sha256(run3.best) and meta["init_from"]["epoch"] >= 0
    # it starts where run3's best.pt ended, so its first epoch's training loss is that of a trained net
    w, c = _rows(warm.metrics)[0], _rows(cold.metrics)[0]
    assert float(w["train_attention_loss"]) < 0.8 * float(c["train_attention_loss"])
    with pytest.raises(SumodriveError, match="another architecture.*backbone_width"):
        wide = replace(tiny_preset, model=replace(tiny_preset.model, backbone_width=16))
        train(cfg(data, tmp_path / "wide", epochs=1, preset=wide, init_from=run3.best))
    with pytest.raises(SumodriveError, match="--init-from and --backbone-weights"):
        cfg(data, tmp_path / "both", init_from=run3.best, backbone_weights=run3.best)
    assert not (tmp_path / "wide" / "last.pt").exists()


@pytest.mark.parametrize("delay_s", [0.0, 0.3, 1.0])
def test_sigterm_to_the_group_mid_epoch_is_one_line_and_resumes(delay_s, data, tmp_path):
    """``kill`` of the whole process group (as a terminal's close or a session's end does) while a
    loader worker feeds the epoch: exit 143, one line and no traceback (the worker's death by the
    same signal is no error of its own), no process left behind, and what was written (``last.pt``,
    ``metrics.csv``) is whole, so the same command resumes after the last finished epoch."""
    import os
    import signal
    import subprocess
    import sys
    import time

    from tests.harness.procs import kill_group, left_behind, process_group

    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "sumodrive", "train", "--data", str(data), "--preset", "cpu", "--epochs", "60",
           "--frame-stride", "1", "--loader-workers", "1", "--threads", "1", "--out", str(out), "--no-progress"]
    proc = subprocess.Popen(cmd, cwd=Path(__file__).resolve().parents[2], start_new_session=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)  # fmt: skip
    deadline = time.monotonic() + 300
    try:
        # an epoch is done and the next one's loader worker is up: the signal lands mid-epoch
        while not ((out / "metrics.csv").is_file() and len(_rows(out / "metrics.csv")) >= 1
                   and len(process_group(proc.pid)) >= 2):  # fmt: skip
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "no epoch finished"
            time.sleep(0.05)
        time.sleep(delay_s)
        os.killpg(proc.pid, signal.SIGTERM)
        _out, err = proc.communicate(timeout=60)
        assert proc.returncode == 143, err
        assert "Traceback" not in err and "Exception ignored" not in err and "Error" not in err, err
        assert err.strip().splitlines()[-1].startswith("terminated") and "resumes" in err, err
        assert not left_behind(proc.pid), f"left behind: {process_group(proc.pid)}"
    finally:
        kill_group(proc.pid)
    # last.pt is the commit point, written after the epoch's metrics row: the row of an epoch whose
    # last.pt the signal cut off is there too, and the resume repeats that epoch
    done = len(_rows(out / "metrics.csv"))
    last = read_checkpoint(out / "last.pt").meta["epoch"]
    assert 1 <= done < 60 and last in (done - 1, done - 2)
    from sumodrive.harness.cli import main

    assert main(cmd[3:] + ["--epochs", str(last + 2)]) == 0
    assert [int(r["epoch"]) for r in _rows(out / "metrics.csv")] == list(range(last + 2))

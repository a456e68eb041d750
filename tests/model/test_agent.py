"""The policy agent on real checkpoints: preprocessing as in training, a real quickstart episode,
clear errors for bad files, and the attention figure."""

from __future__ import annotations

import json
import shutil
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import pytest
import torch

from sumodrive.harness.cli import main
from sumodrive.harness.core.config import load_suite
from sumodrive.harness.core.dataformat import CAMERAS
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import Observation
from sumodrive.harness.eval.episode import run_episode
from sumodrive.harness.runs.agents import resolve_agent
from sumodrive.harness.runs.results import is_error_status, read_episodes
from sumodrive.model.agent import PolicyAgent, controls_from_actions, load_policy_agent
from sumodrive.model.attention_fig import figure_size
from sumodrive.model.checkpoint import read_checkpoint, save_checkpoint
from sumodrive.model.cilpp import CILpp
from sumodrive.model.dataset import DrivingDataset, list_episodes, read_frame_pngs
from sumodrive.model.train import TrainConfig, train
from sumodrive.render.version import APPEARANCE_VERSION

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def data(tmp_path_factory, collect_tiny) -> Path:
    return collect_tiny(tmp_path_factory.mktemp("agent") / "DATA")


@pytest.fixture(scope="module")
def checkpoint(data, tmp_path_factory, tiny_preset) -> Path:
    out = tmp_path_factory.mktemp("policy")
    return train(TrainConfig(data=data, out=out, preset=tiny_preset, method="att-loss", epochs=1, progress=False)).best


def _obs(ep, frame: int, speed: float = 3.0, command: int = 4) -> Observation:
    rgb, _, depth = read_frame_pngs(ep, frame)
    frames = {cam: {"rgb": rgb[k], "depth": depth[k]} for k, cam in enumerate(CAMERAS)}
    return Observation(0.0, speed, command, frames)


def test_controls_follow_the_cilpp_mapping():
    c = controls_from_actions(0.2, 0.6)
    assert (c.steer, c.throttle, c.brake) == pytest.approx((0.2, 0.6, 0.0))
    c = controls_from_actions(-1.7, -0.3)
    assert (c.steer, c.throttle, c.brake) == pytest.approx((-1.0, 0.0, 0.3))
    c = controls_from_actions(0.0, 2.0)
    assert (c.throttle, c.brake) == (1.0, 0.0)


def test_preprocessing_equals_the_training_samples(data, checkpoint, tiny_preset):
    """The agent's network input for a recorded frame is the dataset's sample, also when the
    network's size differs from the recording (area resize)."""
    ep = list_episodes(data)[0]
    agent = load_policy_agent(checkpoint)
    assert [c.name for c in agent.sensors().cameras] == list(CAMERAS)
    assert {(c.width_px, c.height_px) for c in agent.sensors().cameras} == {(48, 48)}
    assert agent.sensors().modalities == frozenset({"rgb"})
    images, _ = agent.preprocess(_obs(ep, 7))
    sample = DrivingDataset(data, [ep], image_size=(48, 48), grid=tiny_preset.token_grid, progress=False)[7]
    assert torch.equal(images[0], sample["images"])
    # speed and command as in training: the agent's actions are the model's on the dataset sample
    speed_mps = float(sample["speed"]) * 12.0 - 1.0
    got = agent.actions(_obs(ep, 7, speed=speed_mps, command=int(sample["command"].argmax()) + 1))
    with torch.no_grad():
        ref, _ = agent.model(sample["images"][None], sample["speed"][None], sample["command"][None])
    assert got == pytest.approx((float(ref[0, 0]), float(ref[0, 1])), abs=1e-5)
    # a 32 px network on the 48 px recording
    small_cfg = replace(agent.config, image_size=(32, 32))
    meta = {**agent.meta, "preprocessing": {**agent.meta["preprocessing"], "image_size": [32, 32]}}
    small = PolicyAgent(CILpp(small_cfg), meta)
    images, _ = small.preprocess(_obs(ep, 7))
    sample = DrivingDataset(data, [ep], image_size=(32, 32), grid=(2, 2), progress=False)[7]
    assert torch.equal(images[0], sample["images"])


def test_policy_drives_a_real_quickstart_episode(checkpoint):
    agent = resolve_agent(str(checkpoint))
    assert isinstance(agent, PolicyAgent)
    # Leaderboard rules: a collision of the (barely trained) policy is charged, the episode goes on
    suite = replace(load_suite("quickstart"), protocol="leaderboard")
    res = run_episode(suite, 0, suite.weathers[0], 0, agent, max_steps=60)
    assert res.steps == 60 and res.status == "Running"
    log = res.log
    assert len(log.steer) == 60
    assert np.all(np.abs(log.steer) <= 1) and np.all((log.throttle >= 0) & (log.throttle <= 1))
    assert np.all((log.brake >= 0) & (log.brake <= 1)) and np.all(log.throttle * log.brake == 0)
    assert np.isfinite(log.x_m).all()
    # deterministic: the same episode again gives the same trajectory
    again = run_episode(suite, 0, suite.weathers[0], 0, resolve_agent(str(checkpoint)), max_steps=20)
    assert np.array_equal(again.log.steer, log.steer[:20])


def test_fast_engine_gives_the_eager_actions_and_repeats_bit_for_bit(data, checkpoint):
    """The default (fast) engine against the plain CIL++ forward on recorded frames: within the
    float32 tolerance (1e-3; measured ~1e-6); a fresh load, and the net without the TorchScript
    freeze, give the same actions bit for bit. bf16 is an option with a looser tolerance."""
    ep = list_episodes(data)[0]
    fast, eager = load_policy_agent(checkpoint), load_policy_agent(checkpoint, engine="eager")
    bf16 = load_policy_agent(checkpoint, precision="bf16")
    assert fast.net is not None and eager.net is None and str(fast.device) == "cpu"
    again = load_policy_agent(checkpoint, device="cpu")
    unfrozen = load_policy_agent(checkpoint, jit=False)
    for frame, speed, command in ((3, 0.0, 4), (11, 4.5, 1), (20, 8.0, 3), (30, 2.0, 2)):
        obs = _obs(ep, frame, speed, command)
        got, ref = fast.actions(obs), eager.actions(obs)
        assert max(abs(a - b) for a, b in zip(got, ref, strict=True)) <= 1e-5
        assert fast._frozen is not None  # frozen with TorchScript at the first step (CPU)
        assert again.actions(obs) == got and fast.actions(obs) == got and unfrozen.actions(obs) == got
        assert max(abs(a - b) for a, b in zip(bf16.actions(obs), ref, strict=True)) <= 5e-2
    with pytest.raises(SumodriveError, match="engine"):
        load_policy_agent(checkpoint, engine="jit")
    with pytest.raises(SumodriveError, match="fp32 only"):
        load_policy_agent(checkpoint, engine="eager", precision="bf16")


def _suite_one_route(path: Path) -> Path:
    import yaml

    raw = yaml.safe_load(load_suite("quickstart").path.read_text())
    raw.update(routes=raw["routes"][:1], seeds=[0], protocol="nocrash")
    path.write_text(yaml.safe_dump(raw))
    return path


def test_evaluate_a_checkpoint_on_device_cpu_end_to_end(checkpoint, tmp_path, capsys, monkeypatch):
    """``--device cpu``: the runner hands the device to the worker's agent, the manifest records
    it, and the episode replays bit for bit on the recorded device."""
    import sumodrive.harness.runs.agents as agents

    seen, real = [], agents.resolve_agent

    def spy(spec, device="cpu", **kwargs):
        seen.append(device)
        return real(spec, device, **kwargs)

    monkeypatch.setattr(agents, "resolve_agent", spy)
    suite, out = _suite_one_route(tmp_path / "one.yaml"), tmp_path / "run"
    argv = ["evaluate", "--suite", str(suite), "--agent", str(checkpoint), "--device", "cpu", "--workers", "0",
            "--out", str(out), "--no-progress"]  # fmt: skip
    assert main(argv) == 0  # (1 would mean an errored episode)
    assert seen == ["cpu", "cpu"]  # the probe, then the episode's worker
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["device"] == "cpu" and manifest["devices"] == ["cpu"] and manifest["agent"]["kind"] == "checkpoint"
    row = read_episodes(out).iloc[0]
    assert row.steps > 0 and not is_error_status(row.status)
    assert main(["replay", str(out), "--episode", "0:ClearNoon:0", "--check"]) == 0  # the run's device: cpu
    assert "check: identical" in capsys.readouterr().out
    # a spawned worker process (the task carries the device) drives the same episode bit for bit
    monkeypatch.undo()
    pooled = tmp_path / "pooled"
    assert main([*argv[:7], "--workers", "1", "--out", str(pooled), "--no-progress"]) == 0
    assert read_episodes(pooled).trajectory_sha256.iloc[0] == row.trajectory_sha256
    # resuming with --device auto on a CPU machine is the same device; nothing is refused
    if not torch.cuda.is_available():
        assert main([*argv[:5], "--device", "auto", *argv[7:]]) == 0
        assert json.loads((out / "manifest.json").read_text())["devices"] == ["cpu"]
    # a folder begun on another device is resumed, not refused; the manifest keeps both
    (out / "manifest.json").write_text(json.dumps({**manifest, "device": "cuda:0", "devices": ["cuda:0"]}))
    assert main(argv) == 0
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["device"] == "cpu" and manifest["devices"] == ["cuda:0", "cpu"]


@pytest.mark.skipif(torch.cuda.is_available(), reason="needs a machine without CUDA")
def test_device_cuda_without_cuda_fails_cleanly(checkpoint, tmp_path, capsys):
    for argv in (
        ["evaluate", "--agent", str(checkpoint), "--device", "cuda", "--out", str(tmp_path / "r")],
        ["evaluate", "--agent", str(checkpoint), "--device", "cuda:1", "--out", str(tmp_path / "r")],
        ["train", "--data", str(tmp_path), "--device", "cuda", "--out", str(tmp_path / "t")],
    ):
        line = _error_line(capsys, argv)
        assert "CUDA is not available" in line and "--device cpu" in line, line
    assert not (tmp_path / "r").exists()  # refused before the run folder is made
    assert "--device must be" in _error_line(capsys, ["evaluate", "--agent", str(checkpoint), "--device", "gpu"])
    with pytest.raises(SumodriveError, match="CUDA is not available"):
        load_policy_agent(checkpoint, device="cuda")
    # a run made on cuda (as its manifest says) replays there by default: a clean error naming --device cpu
    run = tmp_path / "cudarun"
    evaluate_run = ["evaluate", "--suite", str(_suite_one_route(tmp_path / "s.yaml")), "--agent", str(checkpoint),
                    "--workers", "0", "--out", str(run), "--no-progress"]  # fmt: skip
    assert main(evaluate_run) == 0
    capsys.readouterr()
    manifest = json.loads((run / "manifest.json").read_text())
    (run / "manifest.json").write_text(json.dumps({**manifest, "device": "cuda:0", "devices": ["cuda:0"]}))
    line = _error_line(capsys, ["replay", str(run), "--episode", "0:ClearNoon:0", "--check"])
    assert "was run on cuda:0" in line and "--device cpu" in line
    # on the CPU it replays, with a note if the trajectory differed
    assert main(["replay", str(run), "--episode", "0:ClearNoon:0", "--device", "cpu"]) == 0


def _error_line(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ")
    return err[0]


def test_bad_checkpoints_get_one_line_errors(checkpoint, tmp_path, capsys):
    text = tmp_path / "notes.txt"
    text.write_text("not a checkpoint\n")
    with pytest.raises(SumodriveError, match="not a readable torch file"):
        resolve_agent(str(text))
    assert "not a readable torch file" in _error_line(capsys, ["evaluate", "--agent", str(text), "--out",
                                                               str(tmp_path / "run")])  # fmt: skip
    model, meta = load_policy_agent(checkpoint).model, read_checkpoint(checkpoint).meta
    keep = {k: v for k, v in meta.items() if k not in ("config", "command_codes")}
    old = save_checkpoint(
        tmp_path / "old.pt", model, model.config, {**keep, "appearance_version": APPEARANCE_VERSION + 1}
    )
    with pytest.raises(SumodriveError, match="appearance version"):
        resolve_agent(str(old))
    assert "appearance version" in _error_line(capsys, ["evaluate", "--agent", str(old), "--out", str(tmp_path / "r")])
    # weights that do not fit the stored architecture
    payload = torch.load(checkpoint, weights_only=True)
    m = json.loads(payload["meta_json"])
    m["config"]["d_model"] = 64
    payload["meta_json"] = json.dumps(m)
    bad = tmp_path / "bad.pt"
    torch.save(payload, bad)
    with pytest.raises(SumodriveError, match="do not match its architecture"):
        resolve_agent(str(bad))
    assert "do not match" in _error_line(capsys, ["evaluate", "--agent", str(bad), "--out", str(tmp_path / "r2")])


def test_attention_figure_is_written_with_its_size(data, checkpoint, tmp_path, capsys):
    ep = list_episodes(data)[0]
    out = tmp_path / "fig" / "attention.png"
    assert main(["attention", str(checkpoint), "--data", str(data), "--frame", f"{ep.name}:5", "--out", str(out)]) == 0
    image = cv2.imread(str(out))
    assert image.shape == (*figure_size(3), 3)
    assert image.std() > 10  # not a blank canvas
    # on a copy of the collection without its cache, the cache build (the long part) shows its bar,
    # unless --no-progress; the figure is the same
    capsys.readouterr()
    for name, flags in (("bar", []), ("quiet", ["--no-progress"])):
        shutil.copytree(data, tmp_path / name, ignore=shutil.ignore_patterns("cache"))
        assert main(["attention", str(checkpoint), "--data", str(tmp_path / name), "--frame", f"{ep.name}:5",
                     "--out", str(tmp_path / f"{name}.png"), *flags]) == 0  # fmt: skip
        assert (tmp_path / f"{name}.png").read_bytes() == out.read_bytes()
        err = capsys.readouterr().err
        if flags:
            assert err == ""
        else:
            bar = err.rsplit("\r", 1)[-1]
            assert bar.startswith("cache ") and "100%|" in bar and f"| {ep.frames}/{ep.frames} [" in bar, err
    err = _error_line(capsys, ["attention", str(checkpoint), "--data", str(data), "--frame", f"{ep.name}:9999",
                               "--out", str(out)])  # fmt: skip
    assert "frames 0.." in err

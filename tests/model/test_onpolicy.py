"""On-policy collection (DAgger with the expert as labeller) on a real tiny run: a tiny policy
trained on a tiny expert collection drives, the expert labels every frame and drives the segments
the mixture gives it; the rounds append to the dataset and train reads them together."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from sumodrive.harness.cli import main
from sumodrive.harness.core.dataformat import CAMERAS, EPISODES_DIR, FRAMES_TABLE, frame_drivers
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import EpisodeInfo, Observation
from sumodrive.harness.data.collect import CollectConfig, collect, frames_table_sha256
from sumodrive.model.agent import load_policy_agent
from sumodrive.model.checkpoint import read_checkpoint
from sumodrive.model.dataset import list_episodes, read_frame_pngs, select_episodes
from sumodrive.model.train import TrainConfig, train

torch.set_num_threads(1)

#: The tiny expert collection's conditions (tests/model/conftest.py: town01, regular, ClearNoon, seed 1, 48 px).
BASE = CollectConfig(town="town01", density="regular", weathers=("ClearNoon",), hours=0.003, out=Path("."), seed=1,
                     image_size_px=48, max_episode_s=3.6, progress=False)  # fmt: skip


@pytest.fixture(scope="module")
def policy(tmp_path_factory, collect_tiny, tiny_preset) -> Path:
    data = collect_tiny(tmp_path_factory.mktemp("onpolicy") / "DATA")
    out = tmp_path_factory.mktemp("policy")
    return train(TrainConfig(data=data, out=out, preset=tiny_preset, method="att-loss", epochs=1, progress=False)).best


def _tables(data: Path) -> dict[str, pd.DataFrame]:
    root = data / EPISODES_DIR
    return {p.name: pd.read_csv(p / FRAMES_TABLE) for p in sorted(root.iterdir()) if not p.name.startswith(".")}


def _digests(data: Path) -> dict[str, str]:
    root = data / EPISODES_DIR
    return {p.name: frames_table_sha256(p) for p in sorted(root.iterdir()) if not p.name.startswith(".")}


@pytest.fixture(scope="module")
def onpolicy(policy, tmp_path_factory) -> Path:
    """Round 1 of on-policy data: the policy drives, the expert takes 0.5 s segments with probability 0.5."""
    out = tmp_path_factory.mktemp("round1") / "DATA"
    collect(replace(BASE, out=out, driver=str(policy), beta=0.5, round=1, segment_s=0.5))
    return out


def test_policy_frames_execute_the_policy_and_carry_the_expert_label(policy, onpolicy):
    agent = load_policy_agent(policy)
    tables = _tables(onpolicy)
    assert tables and all("_r1_" in name for name in tables)
    n_policy = n_expert = 0
    for name, t in tables.items():
        ep = next(e for e in list_episodes(onpolicy) if e.name == name)
        meta = json.loads((ep.folder / "episode.json").read_text())
        drove = frame_drivers(t)
        assert meta["policy_frames"] == int(drove.sum()) and meta["round"] == 1
        assert meta["driver"]["beta"] == 0.5 and len(meta["driver"]["sha256"]) == 64
        # replay the policy on the recorded frames, in order: its actions are the executed controls
        agent.reset(EpisodeInfo("collect", "town01", ep.index, "ClearNoon", 1, 4, 0.1, np.zeros((2, 2))))
        for i, row in t.iterrows():
            rgb, _, _ = read_frame_pngs(ep, i)
            obs = Observation(float(row.time_s), float(row.speed_mps), int(row.command),
                              {cam: {"rgb": rgb[k]} for k, cam in enumerate(CAMERAS)})  # fmt: skip
            c = agent.act(obs).clipped()
            executed = (row.exec_steer, row.exec_throttle, row.exec_brake)
            label = (row.steer, row.throttle, row.brake)
            if drove[i]:
                assert executed == (c.steer, c.throttle, c.brake)
                n_policy += 1
            else:
                assert executed == label  # the expert drove its own clean control
                n_expert += 1
        assert (t.noise == 0).all()
    assert n_policy > 10 and n_expert > 10
    # the expert labels the frames the policy drove: labels differ from what was executed
    every = pd.concat(tables.values())
    on_policy = every[frame_drivers(every)]
    assert (on_policy[["steer", "throttle", "brake"]].to_numpy() != on_policy[
        ["exec_steer", "exec_throttle", "exec_brake"]].to_numpy()).any(axis=1).mean() > 0.5  # fmt: skip


def test_the_label_is_the_experts_control_and_beta_one_is_expert_collection(policy, tmp_path):
    expert = tmp_path / "expert"
    collect(replace(BASE, out=expert))
    # --beta 1: the expert drives every segment: the frames of plain expert collection
    mixed = tmp_path / "beta1"
    collect(replace(BASE, out=mixed, driver=str(policy), beta=1.0))
    assert _digests(mixed) == _digests(expert)
    # --beta 0: the policy drives all; the first frame's label is the expert's control in the same
    # state (same route, traffic and start), and the policy's control moves the ego elsewhere
    alone = tmp_path / "beta0"
    collect(replace(BASE, out=alone, driver=str(policy), beta=0.0))
    a, e = _tables(alone), _tables(expert)
    assert set(e) <= set(a)  # the policy's episodes may end early: further episodes fill the frames
    assert sum(len(t) for t in a.values()) == sum(len(t) for t in e.values())
    for name in e:
        ta, te = a[name], e[name]
        assert frame_drivers(ta).all()
        cols = ["steer", "throttle", "brake", "speed_mps", "x_m", "y_m"]
        assert ta.loc[0, cols].tolist() == te.loc[0, cols].tolist()
    moved = [not np.allclose(a[n][["x_m", "y_m"]].to_numpy()[: len(e[n])], e[n][["x_m", "y_m"]].to_numpy()[: len(a[n])])
             for n in e]  # fmt: skip
    assert any(moved)


def test_same_seed_same_data_and_kill_resume(policy, onpolicy, tmp_path):
    again = tmp_path / "again"
    config = replace(BASE, out=again, driver=str(policy), beta=0.5, round=1, segment_s=0.5)

    class Kill(Exception):
        pass

    def stop(_meta):
        raise Kill

    with pytest.raises(Kill):
        collect(config, on_episode=stop)
    assert len(_digests(again)) == 1
    collect(config)  # resumes: the episode on disk is kept, the others recorded
    assert _digests(again) == _digests(onpolicy)


def test_rounds_append_and_train_reads_them_together(policy, onpolicy, tmp_path, tiny_preset, capsys):
    data = tmp_path / "DATA"
    collect(replace(BASE, out=data))
    with pytest.raises(SumodriveError, match="--driver"):
        collect(replace(BASE, out=data, round=1, beta=0.5))  # a mixture needs a driver
    with pytest.raises(SumodriveError, match="noise-injection"):
        collect(replace(BASE, out=data, driver=str(policy), round=1, noise_injection=0.1))
    assert main(["collect", "--town", "town01", "--density", "regular", "--weathers", "ClearNoon", "--hours", "0.003",
                 "--out", str(data), "--seed", "1", "--image-size", "48", "--max-episode-s", "3.6", "--no-progress",
                 "--driver", str(policy), "--beta", "0.5", "--round", "1", "--segment-s", "0.5"]) == 0  # fmt: skip
    assert "driven by a policy" in capsys.readouterr().out
    manifest = json.loads((data / "manifest.json").read_text())
    assert set(manifest["by_round"]) == {"0", "1"} and manifest["policy_frames"] > 0
    assert {k: v for k, v in _digests(data).items() if "_r1_" in k} == _digests(onpolicy)
    eps = list_episodes(data)
    assert {e.round for e in eps} == {0, 1}
    # a subset by hours keeps both rounds
    sub = select_episodes(eps, hours=0.002, seed=0)
    assert {e.round for e in sub} == {0, 1}
    # changing the mixture of a round on disk is refused
    with pytest.raises(SumodriveError, match="beta"):
        collect(replace(BASE, out=data, driver=str(policy), beta=0.25, round=1, segment_s=0.5))
    result = train(TrainConfig(data=data, out=tmp_path / "run", preset=tiny_preset, method="cilpp", epochs=1,
                               progress=False))  # fmt: skip
    meta = read_checkpoint(result.best).meta
    assert set(meta["rounds_used"]) == {"0", "1"}
    assert any("_r1_" in n for n in meta["train_episodes"] + meta["val_episodes"])
    assert sum(meta["rounds_used"].values()) == sum(e.frames for e in eps)

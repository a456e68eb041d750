"""CIL++ network: shapes, token order, mask modes, config, presets."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest
import torch

from sumodrive.model.cilpp import (
    CILpp,
    CILppConfig,
    command_onehot,
    flatten_camera_major,
    normalise_images,
    normalise_speed,
    token_grid,
)
from sumodrive.model.presets import PRESETS, get_preset

torch.set_num_threads(1)


@pytest.fixture
def small(small_config):
    """The shared small configuration, 4 commands."""
    return small_config(n_commands=4)


def make_inputs(config: CILppConfig, batch: int = 2, seed: int = 0, masks: bool = False):
    g = torch.Generator().manual_seed(seed)
    h, w = config.image_size
    images = torch.randn(batch, config.n_cameras, 3, h, w, generator=g)
    speed = torch.rand(batch, generator=g)
    commands = torch.eye(config.n_commands)[torch.arange(batch) % config.n_commands]
    m = (torch.rand(batch, config.n_cameras, h, w, generator=g) > 0.5).float() if masks else None
    return images, speed, commands, m


@pytest.mark.parametrize("n_cameras", [1, 3])
@pytest.mark.parametrize("n_commands", [4, 6])
def test_output_and_attention_shapes(n_cameras, n_commands, small):
    cfg = replace(small, n_cameras=n_cameras, n_commands=n_commands, n_layers=4)
    torch.manual_seed(0)
    model = CILpp(cfg)
    images, speed, commands, _ = make_inputs(cfg)
    actions, attentions = model(images, speed, commands)
    n = n_cameras * 2 * 2  # 64 px -> 2x2 tokens per camera after layer4
    assert cfg.n_tokens == n
    assert actions.shape == (2, 2)
    assert len(attentions) == 4
    for a in attentions:
        assert a.shape == (2, n, n)
        torch.testing.assert_close(a.sum(dim=-1), torch.ones(2, n))
        assert (a >= 0).all()


def test_token_grid(small):
    assert token_grid(PRESETS["paper"].model) == (10, 10)
    assert PRESETS["paper"].model.n_tokens == 300
    assert token_grid(replace(small, backbone_cut="layer3", image_size=(96, 128))) == (6, 8)


def test_projection_only_when_widths_differ(small):
    assert CILpp(small).token_proj is not None  # 8 * 8 = 64 channels -> 32
    same = replace(small, d_model=64)
    assert not same.projects_tokens and CILpp(same).token_proj is None


def test_flatten_camera_major_index():
    b, k, c, h, w = 1, 3, 2, 2, 3
    feats = torch.zeros(b, k, c, h, w)
    for cam in range(k):
        for r in range(h):
            for col in range(w):
                feats[0, cam, :, r, col] = torch.tensor([100 * cam + 10 * r + col, -1.0])
    tokens = flatten_camera_major(feats)
    assert tokens.shape == (1, k * h * w, c)
    for cam in range(k):
        for r in range(h):
            for col in range(w):
                assert tokens[0, cam * h * w + r * w + col, 0] == 100 * cam + 10 * r + col


def test_model_token_order_is_camera_major(small):
    # 160 px, cut after layer3 -> 10x10 tokens per camera, 16 px per cell. The receptive field of
    # a layer3 cell reaches ~105 px from its centre, so a change in the top-right corner cannot
    # reach the bottom-left cell.
    cfg = replace(small, backbone_cut="layer3", image_size=(160, 160))
    torch.manual_seed(0)
    model = CILpp(cfg).eval()
    images, _, _, _ = make_inputs(cfg, batch=2)
    changed = images.clone()
    changed[0, 2, :, :8, -8:] += 3.0  # sample 0, camera 2, top-right corner only
    with torch.no_grad():
        diffs = (model.encode_tokens(changed) - model.encode_tokens(images)).abs().amax(dim=-1)  # (B, N)
    h, w = token_grid(cfg)
    assert (h, w) == (10, 10)
    assert torch.count_nonzero(diffs[1]) == 0  # the other sample is untouched
    diff = diffs[0]
    assert torch.count_nonzero(diff[: 2 * h * w]) == 0  # cameras 0 and 1 untouched
    assert diff[2 * h * w + 0 * w + (w - 1)] > 0  # camera 2, row 0, last column
    assert diff[2 * h * w + (h - 1) * w + 0] == 0  # camera 2, last row, column 0: out of reach


def test_soft_mask_half_equals_rgb_only_net(small):
    cfg = replace(small, mask_mode="soft")
    torch.manual_seed(0)
    soft = CILpp(cfg).eval()
    assert soft.backbone.conv1.weight.shape[1] == 4
    plain = CILpp(replace(cfg, mask_mode="none")).eval()
    sd = soft.state_dict()
    sd["backbone.conv1.weight"] = sd["backbone.conv1.weight"][:, :3]
    plain.load_state_dict(sd)
    images, speed, commands, masks = make_inputs(cfg, masks=True)
    with torch.no_grad():
        # A mask of 0.5 normalises to 0: the 4th filter sees nothing.
        half, _ = soft(images, speed, commands, torch.full_like(masks, 0.5))
        ref, _ = plain(images, speed, commands)
        torch.testing.assert_close(half, ref)
        other, _ = soft(images, speed, commands, masks)
    assert not torch.allclose(other, ref)


def test_hard_mask_multiplies_images(small):
    cfg = replace(small, mask_mode="hard")
    torch.manual_seed(0)
    hard = CILpp(cfg).eval()
    plain = CILpp(replace(cfg, mask_mode="none")).eval()
    plain.load_state_dict(hard.state_dict())
    images, speed, commands, masks = make_inputs(cfg, masks=True)
    with torch.no_grad():
        torch.testing.assert_close(
            hard(images, speed, commands, masks)[0], plain(images * masks[:, :, None], speed, commands)[0]
        )
        torch.testing.assert_close(
            hard(images, speed, commands, torch.ones_like(masks))[0], plain(images, speed, commands)[0]
        )


def test_speed_and_command_change_actions(small):
    torch.manual_seed(0)
    model = CILpp(small).eval()
    images, speed, commands, _ = make_inputs(small)
    with torch.no_grad():
        base, _ = model(images, speed, commands)
        faster, _ = model(images, speed + 0.5, commands)
        other_cmd, _ = model(images, speed, commands.roll(1, dims=1))
    assert not torch.allclose(base, faster)
    assert not torch.allclose(base, other_cmd)


def test_init(small):
    model = CILpp(small)
    assert torch.count_nonzero(model.pos_embed) == 0
    for name, m in model.named_modules():
        if isinstance(m, torch.nn.Linear):
            assert torch.all(m.bias == 0.1), name
    assert model.backbone.conv1.bias is None


def test_input_errors(small):
    model = CILpp(small)
    images, speed, commands, _ = make_inputs(small)
    with pytest.raises(ValueError, match="images must be"):
        model(images[:, :2], speed, commands)
    with pytest.raises(ValueError, match="command_onehot"):
        model(images, speed, torch.zeros(2, 6))
    with pytest.raises(ValueError, match="speed"):
        model(images, speed[:1], commands)
    with pytest.raises(ValueError, match="mask_mode is 'none'"):
        model(images, speed, commands, torch.zeros(2, 3, 64, 64))
    soft = CILpp(replace(small, mask_mode="soft"))
    with pytest.raises(ValueError, match="needs masks"):
        soft(images, speed, commands)


def test_config_json_round_trip_and_validation(small):
    d = json.loads(json.dumps(small.to_dict()))
    assert d["image_size"] == [64, 64]
    assert CILppConfig.from_dict(d) == small
    with pytest.raises(ValueError, match="unknown CILppConfig keys"):
        CILppConfig.from_dict({**d, "dropout": 0.1})
    for bad in (
        {"backbone_depth": 50},
        {"n_commands": 5},
        {"d_model": 30},
        {"mask_mode": "both"},
        {"backbone_cut": "layer2"},
        {"n_cameras": 0},
    ):
        with pytest.raises(ValueError):
            replace(small, **bad)


def test_presets():
    paper, cpu = get_preset("paper"), get_preset("cpu")
    assert paper.image_size == (300, 300) and paper.batch_size == 120 and paper.epochs == 80
    assert paper.model.backbone_depth == 34 and paper.model.d_model == 512 and not paper.model.projects_tokens
    assert [paper.lr_at_epoch(e) for e in (0, 29, 30, 50, 65, 79)] == pytest.approx(
        [1e-4, 1e-4, 5e-5, 2.5e-5, 1.25e-5, 1.25e-5]
    )
    h, w = cpu.token_grid
    assert h >= 6 and w >= 6
    assert cpu.grad_clip_norm == 1.0
    assert get_preset("cpu", n_commands=6).model.n_commands == 6
    with pytest.raises(ValueError, match="unknown preset"):
        get_preset("gpu")


def test_preprocessing_helpers():
    rgb = torch.zeros(1, 2, 1, 1, 3, dtype=torch.uint8)
    rgb[0, 1, 0, 0] = torch.tensor([255, 0, 51], dtype=torch.uint8)
    x = normalise_images(rgb)
    assert x.shape == (1, 2, 3, 1, 1)
    # (1 - 0.485) / 0.229 = 2.2489; (0 - 0.456) / 0.224 = -2.0357; (0.2 - 0.406) / 0.225 = -0.9156
    torch.testing.assert_close(x[0, 1, :, 0, 0], torch.tensor([2.2489, -2.0357, -0.9156]), atol=1e-4, rtol=0)
    torch.testing.assert_close(normalise_speed(torch.tensor([-1.0, 5.0, 11.0])), torch.tensor([0.0, 0.5, 1.0]))
    assert command_onehot(torch.tensor([1, 4]), 4).tolist() == [[1, 0, 0, 0], [0, 0, 0, 1]]
    assert command_onehot(torch.tensor([6]), 6).tolist() == [[0, 0, 0, 0, 0, 1]]
    with pytest.raises(ValueError, match="1..4"):
        command_onehot(torch.tensor([5]), 4)
    with pytest.raises(ValueError, match="uint8"):
        normalise_images(torch.zeros(1, 2, 1, 1, 3))


def test_speed_head_reads_the_images_alone_and_old_configs_round_trip(small):
    cfg = replace(small, speed_head=True)
    torch.manual_seed(0)
    model = CILpp(cfg).eval()
    images, speed, commands, _ = make_inputs(cfg)
    with torch.no_grad():
        actions, attentions, pred = model(images, speed, commands, return_speed=True)
        plain_actions, _ = model(images, speed, commands)
        _, _, pred_other_speed = model(images, speed + 0.5, commands, return_speed=True)
        _, _, pred_other_images = model(images.flip(-1), speed, commands, return_speed=True)
    assert pred.shape == (2,) and torch.equal(actions, plain_actions)
    assert torch.equal(pred, pred_other_speed)  # the speed input does not reach the speed head ...
    assert not torch.allclose(pred, pred_other_images)  # ... the images do
    with pytest.raises(ValueError, match="speed_head"):
        CILpp(small)(images, speed, commands, return_speed=True)
    # configs written before the field existed read as speed_head=False, and such a config is written so
    assert "speed_head" not in small.to_dict() and CILppConfig.from_dict(small.to_dict()) == small
    assert CILppConfig.from_dict(cfg.to_dict()) == cfg and cfg.to_dict()["speed_head"] is True


def test_attention_weights_stay_fp32_under_bf16_autocast(small):
    """Under the bf16 autocast of training, the attention block runs in fp32: the weights the loss
    reads are fp32, rows sum to one, and they stay close to the fp32 network's (only the trunk
    before them ran in bf16); outside autocast the arithmetic is the fp32 one, bit for bit."""
    torch.manual_seed(0)
    model = CILpp(small).eval()
    inputs = make_inputs(small, batch=2)
    with torch.no_grad():
        _, fp32 = model(*inputs)
        _, again = model(*inputs)
        with torch.autocast("cpu", dtype=torch.bfloat16):
            actions, mixed = model(*inputs)
    assert actions.dtype == torch.bfloat16
    for a, b, c in zip(fp32, mixed, again, strict=True):
        assert b.dtype == torch.float32 and torch.equal(a, c)
        assert torch.allclose(b.sum(-1), torch.ones_like(b.sum(-1)), atol=1e-5)
        assert (b - a).abs().max() < 0.05 * a.max()


def test_attention_core_only_in_fp32_runs_the_projections_in_bf16(small):
    """``fp32_projections`` off (``TrainPreset.attention_fp32 = "core"``): under bf16 autocast the
    q/k/v and output projections run in bf16 (so the weights differ from the whole-block-fp32
    ones), the scores and softmax still in fp32 (fp32 weights, rows summing to one, close to the
    fp32 network's); outside autocast both settings are the fp32 arithmetic, bit for bit."""
    from sumodrive.model.cilpp import SelfAttention

    torch.manual_seed(0)
    model = CILpp(small).eval()
    inputs = make_inputs(small, batch=2)
    attns = [m for m in model.modules() if isinstance(m, SelfAttention)]
    with torch.no_grad():
        _, fp32 = model(*inputs)
        with torch.autocast("cpu", dtype=torch.bfloat16):
            _, block = model(*inputs)
        for m in attns:
            m.fp32_projections = False
        _, fp32_core = model(*inputs)
        with torch.autocast("cpu", dtype=torch.bfloat16):
            _, core = model(*inputs)
    for a, b, c, d in zip(fp32, fp32_core, block, core, strict=True):
        assert torch.equal(a, b) and d.dtype == torch.float32 and not torch.equal(c, d)
        assert torch.allclose(d.sum(-1), torch.ones_like(d.sum(-1)), atol=1e-5)
        assert (d - a).abs().max() < 0.05 * a.max()

"""Action and attention losses: hand-computed values, gradients, token order."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest
import torch
import torch.nn.functional as F

from sumodrive.model.cilpp import CILpp, flatten_camera_major, token_grid
from sumodrive.model.losses import action_loss, attention_loss
from sumodrive.model.masks import area_resize, attention_target

torch.set_num_threads(1)


@pytest.fixture
def small(small_config):
    """The shared small configuration, 4 commands."""
    return small_config(n_commands=4)


def test_action_loss_hand_case():
    pred = torch.tensor([[0.5, 0.2], [0.0, -1.0]])
    target = torch.tensor([[0.0, 0.0], [0.5, 0.0]])
    # sample 0: 0.5*0.5 + 0.5*0.2 = 0.35; sample 1: 0.5*0.5 + 0.5*1.0 = 0.75; mean 0.55
    assert action_loss(pred, target).item() == pytest.approx(0.55)
    assert action_loss(target, target).item() == 0.0
    with pytest.raises(ValueError, match=r"\(B, 2\)"):
        action_loss(pred[:, :1], target[:, :1])


def test_attention_loss_hand_case():
    # Rows (queries) of sample 0 average to a = [0.4, 0.6].
    att = torch.tensor([[[0.6, 0.4], [0.2, 0.8]], [[0.5, 0.5], [0.5, 0.5]]])
    target = torch.tensor([[0.5, 0.5], [0.0, 0.0]])
    # KL = 0.5 ln(0.5/0.4) + 0.5 ln(0.5/0.6) = 0.5 * 0.2231436 - 0.5 * 0.1823216 = 0.0204110;
    # sample 1 has an all-zero target and adds 0; batch mean over 2 samples -> 0.0102055.
    expected = (0.5 * math.log(0.5 / 0.4) + 0.5 * math.log(0.5 / 0.6)) / 2
    assert expected == pytest.approx(0.0102055, abs=1e-7)
    assert attention_loss(att, target).item() == pytest.approx(expected, rel=1e-5)
    # A zero entry in the target: 1 * ln(1 / 0.4) = 0.9162907, 0 * log 0 = 0.
    one_hot = torch.tensor([[1.0, 0.0]])
    assert attention_loss(att[:1], one_hot).item() == pytest.approx(0.9162907, rel=1e-6)


def test_attention_loss_zero_at_target_and_matches_kl_div():
    g = torch.Generator().manual_seed(0)
    t = torch.rand(3, 5, generator=g)
    t = t / t.sum(dim=1, keepdim=True)
    att = t[:, None, :].expand(3, 5, 5).clone()  # every query row equals the target
    assert attention_loss(att, t).item() == pytest.approx(0.0, abs=1e-6)
    other = torch.softmax(torch.randn(3, 5, 5, generator=g), dim=-1)
    ref = F.kl_div(torch.log(other.mean(dim=1) + 1e-12), t, reduction="batchmean")
    torch.testing.assert_close(attention_loss(other, t), ref)
    assert attention_loss(other, t).item() > 0


def test_attention_loss_input_errors():
    att = torch.full((1, 2, 2), 0.5)
    with pytest.raises(ValueError, match="sum to 1"):
        attention_loss(att, torch.tensor([[1.0, 1.0]]))
    with pytest.raises(ValueError, match="non-negative"):
        attention_loss(att, torch.tensor([[1.5, -0.5]]))
    with pytest.raises(ValueError, match=r"\(B, N\)"):
        attention_loss(att, torch.tensor([[1.0, 0.0, 0.0]]))
    with pytest.raises(ValueError, match=r"\(B, N, N\)"):
        attention_loss(torch.full((1, 2, 3), 0.5), torch.tensor([[1.0, 0.0]]))


def test_mask_target_uses_model_token_order():
    # model.masks builds the target; it must flatten cells exactly as the model flattens tokens.
    g = torch.Generator().manual_seed(0)
    masks = torch.rand(2, 3, 8, 12, generator=g)
    cells = torch.from_numpy(area_resize(masks.numpy(), (2, 3))).float()  # (B, K, h, w)
    tokens = flatten_camera_major(cells[:, :, None])[..., 0]  # (B, N), the model's flattening
    target = torch.from_numpy(attention_target(masks.numpy(), (2, 3)))
    torch.testing.assert_close(target, tokens / tokens.sum(dim=1, keepdim=True))


def test_attention_target_picks_changed_camera_tokens(small):
    # A mask only in camera 2's top-right region must put its mass exactly on the tokens that a
    # change of camera 2's top-right pixels moves first in the real model.
    cfg = replace(small, backbone_cut="layer3", image_size=(64, 64))  # 4x4 grid, 16 px cells
    h, w = token_grid(cfg)
    masks = torch.zeros(1, 3, 64, 64)
    masks[0, 2, :16, -16:] = 1.0
    t = torch.from_numpy(attention_target(masks.numpy(), (h, w)))[0]
    assert t.nonzero().flatten().tolist() == [2 * h * w + 0 * w + (w - 1)]
    torch.manual_seed(0)
    model = CILpp(cfg).eval()
    images = torch.randn(1, 3, 3, 64, 64, generator=torch.Generator().manual_seed(1))
    with torch.no_grad():
        diff = (model.encode_tokens(images * (1 + masks[:, :, None])) - model.encode_tokens(images)).abs()
    changed = diff.amax(dim=-1)[0]
    assert torch.count_nonzero(changed[: 2 * h * w]) == 0
    assert changed[t.argmax()] > 0


def test_attention_loss_alone_reaches_backbone(small):
    torch.manual_seed(0)
    model = CILpp(small)
    g = torch.Generator().manual_seed(0)
    images = torch.randn(2, 3, 3, 64, 64, generator=g)
    target = torch.rand(2, small.n_tokens, generator=g)
    target = target / target.sum(dim=1, keepdim=True)
    _, attentions = model(images, torch.rand(2, generator=g), torch.eye(4)[:2])
    attention_loss(attentions[-1], target).backward()
    grad = model.backbone.conv1.weight.grad
    assert grad is not None and grad.abs().sum() > 0
    assert model.action_head[0].weight.grad is None  # the action head is not on this path


def test_adamw_steps_lower_both_losses(small):
    torch.manual_seed(0)
    model = CILpp(small).train()
    g = torch.Generator().manual_seed(3)
    images = torch.randn(4, 3, 3, 64, 64, generator=g)
    speed = torch.rand(4, generator=g)
    commands = torch.eye(4)[torch.tensor([0, 1, 2, 3])]
    actions = torch.rand(4, 2, generator=g) * 2 - 1
    masks = (torch.rand(4, 3, 64, 64, generator=g) > 0.7).float()
    target = torch.from_numpy(attention_target(masks.numpy(), token_grid(small)))
    opt = torch.optim.AdamW(model.parameters(), lr=1e-3)
    history = []
    for _ in range(25):
        pred, attentions = model(images, speed, commands)
        act, att = action_loss(pred, actions), attention_loss(attentions[-1], target)
        history.append((act.item(), att.item()))
        opt.zero_grad()
        (act + att).backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()
    (act0, att0), (act1, att1) = history[0], history[-1]
    assert act1 < 0.5 * act0
    assert att1 < 0.5 * att0

"""InferenceNet, the policy agent's fast engine: the actions of CIL++ (every mask mode, folded
BatchNorm with non-trivial statistics), bit-for-bit repeatable, the caller's model untouched,
bf16 as an option within its looser tolerance, and the device option's spelling and errors."""

from __future__ import annotations

import copy
from dataclasses import replace

import pytest
import torch

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.model.cilpp import CILpp, command_onehot, normalise_speed
from sumodrive.model.device import check_device_spec, resolve_device
from sumodrive.model.inference import InferenceNet, freeze

torch.set_num_threads(1)

#: |action| difference allowed between a float32 engine and the CIL++ forward (measured: ~1e-6)
FP32_TOL = 1e-3
#: bf16 weights and activations: measured up to ~1e-2 on the shipped policy
BF16_TOL = 5e-2


def _trained_like(config) -> CILpp:
    """A CIL++ in eval mode whose BatchNorms have non-trivial running statistics and affine
    parameters (a fresh network's are identity, which would hide a wrong fold)."""
    torch.manual_seed(0)
    model = CILpp(config)
    g = torch.Generator().manual_seed(1)
    for m in model.modules():
        if isinstance(m, torch.nn.BatchNorm2d):
            n = m.num_features
            m.running_mean.copy_(torch.randn(n, generator=g) * 0.1)
            m.running_var.copy_(torch.rand(n, generator=g) + 0.5)
            m.weight.data.copy_(torch.rand(n, generator=g) + 0.5)
            m.bias.data.copy_(torch.randn(n, generator=g) * 0.1)
    with torch.no_grad():
        model.pos_embed.normal_(0, 0.02, generator=g)
    return model.eval()


def _inputs(config, batch: int = 1, seed: int = 2):
    g = torch.Generator().manual_seed(seed)
    h, w = config.image_size
    images = torch.randn(batch, config.n_cameras, 3, h, w, generator=g)
    speed = normalise_speed(torch.rand(batch, generator=g) * 10)
    onehot = command_onehot(torch.randint(1, config.n_commands + 1, (batch,), generator=g), config.n_commands)
    masks = torch.rand(batch, config.n_cameras, h, w, generator=g) if config.mask_mode != "none" else None
    return images, speed, onehot, masks


@pytest.mark.parametrize("mask_mode", ["none", "soft", "hard"])
@pytest.mark.parametrize("channels_last", [True, False])
def test_inference_net_gives_the_cilpp_actions(small_config, mask_mode, channels_last):
    config = replace(small_config(), mask_mode=mask_mode)
    model = _trained_like(config)
    before = copy.deepcopy(model.state_dict())
    net = InferenceNet(model, channels_last=channels_last)
    for batch in (1, 2):
        images, speed, onehot, masks = _inputs(config, batch)
        with torch.no_grad():
            ref, _ = model(images, speed, onehot, masks)
        got = net(images, speed, onehot, masks)
        assert got.shape == (batch, 2) and got.dtype == torch.float32
        assert (got - ref).abs().max().item() <= 1e-5 < FP32_TOL
    # the caller's model is untouched (the net works on a copy)
    assert all(torch.equal(before[k], v) for k, v in model.state_dict().items())
    assert all(p.requires_grad for p in model.parameters())


def test_inference_is_repeatable_bit_for_bit(small_config):
    config = small_config()
    model = _trained_like(config)
    images, speed, onehot, _ = _inputs(config)
    a = InferenceNet(model)(images, speed, onehot)
    b = InferenceNet(_trained_like(config))(images, speed, onehot)  # another build of the same weights
    assert torch.equal(a, b) and torch.equal(a, InferenceNet(model)(images, speed, onehot))


@pytest.mark.parametrize("mask_mode", ["none", "soft"])
def test_the_frozen_net_gives_the_eager_nets_bits(small_config, mask_mode, monkeypatch):
    config = replace(small_config(), mask_mode=mask_mode)
    net = InferenceNet(_trained_like(config))
    images, speed, onehot, masks = _inputs(config)
    example = (images, speed, onehot) if masks is None else (images, speed, onehot, masks)
    frozen = freeze(net, example)
    assert frozen is not None
    other = _inputs(config, seed=5)  # other values of the same shapes
    other = other[:3] if masks is None else other
    assert torch.equal(frozen(*other), net(*other)) and torch.equal(frozen(*example), net(*example))

    # no TorchScript (or a failing trace): None, and the caller keeps the eager net
    def broken(*args, **kwargs):
        raise RuntimeError("no TorchScript here")

    monkeypatch.setattr(torch.jit, "trace", broken)
    assert freeze(net, example) is None


def test_bf16_is_an_option_within_its_tolerance(small_config):
    config = small_config()
    model = _trained_like(config)
    images, speed, onehot, _ = _inputs(config)
    with torch.no_grad():
        ref, _ = model(images, speed, onehot)
    net = InferenceNet(model, precision="bf16")
    got = net(images, speed, onehot)
    assert got.dtype == torch.float32 and net.dtype == torch.bfloat16
    assert (got - ref).abs().max().item() <= BF16_TOL
    assert torch.equal(got, InferenceNet(model, precision="bf16")(images, speed, onehot))
    with pytest.raises(ValueError, match="precision"):
        InferenceNet(model, precision="fp16")


def test_device_specs():
    assert [check_device_spec(s) for s in ("cpu", " CUDA ", "cuda:1", "auto")] == ["cpu", "cuda", "cuda:1", "auto"]
    for bad in ("gpu", "cuda:", "cuda:x", "cpu:0", ""):
        with pytest.raises(SumodriveError, match="--device must be cpu, cuda, cuda:N or auto"):
            check_device_spec(bad)
    assert resolve_device("cpu") == torch.device("cpu")
    assert resolve_device("auto") == (torch.device("cuda", 0) if torch.cuda.is_available() else torch.device("cpu"))


@pytest.mark.skipif(torch.cuda.is_available(), reason="needs a machine without CUDA")
def test_cuda_without_cuda_is_a_one_line_error_naming_the_fix():
    for spec in ("cuda", "cuda:0", "cuda:3"):
        with pytest.raises(SumodriveError, match="CUDA is not available") as err:
            resolve_device(spec)
        assert "--device cpu" in str(err.value) and "\n" not in str(err.value)

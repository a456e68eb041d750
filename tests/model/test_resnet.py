"""Our ResNet against torchvision's layout, written out here from the architecture."""

from __future__ import annotations

import pytest
import torch

from sumodrive.model.resnet import (
    ResNetWeightsError,
    expand_input_filters,
    feature_size,
    load_torchvision_state_dict,
    resnet18,
    resnet34,
)

torch.set_num_threads(1)

BLOCKS = {18: (2, 2, 2, 2), 34: (3, 4, 6, 3)}


def torchvision_layout(depth: int) -> dict[str, tuple[int, ...]]:
    """Key -> shape of torchvision's resnet18/34 state dict (1000-class fc included)."""

    def bn(prefix: str, ch: int) -> dict[str, tuple[int, ...]]:
        return {
            f"{prefix}.weight": (ch,),
            f"{prefix}.bias": (ch,),
            f"{prefix}.running_mean": (ch,),
            f"{prefix}.running_var": (ch,),
            f"{prefix}.num_batches_tracked": (),
        }

    keys: dict[str, tuple[int, ...]] = {"conv1.weight": (64, 3, 7, 7), **bn("bn1", 64)}
    in_ch = 64
    for stage, n_blocks in enumerate(BLOCKS[depth]):
        out_ch = 64 * 2**stage
        for j in range(n_blocks):
            p = f"layer{stage + 1}.{j}"
            block_in = in_ch if j == 0 else out_ch
            keys[f"{p}.conv1.weight"] = (out_ch, block_in, 3, 3)
            keys.update(bn(f"{p}.bn1", out_ch))
            keys[f"{p}.conv2.weight"] = (out_ch, out_ch, 3, 3)
            keys.update(bn(f"{p}.bn2", out_ch))
            if j == 0 and stage > 0:
                keys[f"{p}.downsample.0.weight"] = (out_ch, block_in, 1, 1)
                keys.update(bn(f"{p}.downsample.1", out_ch))
        in_ch = out_ch
    keys["fc.weight"] = (1000, 512)
    keys["fc.bias"] = (1000,)
    return keys


def synthetic_torchvision_state_dict(depth: int, seed: int = 0) -> dict[str, torch.Tensor]:
    """Random tensors in torchvision's layout (positive running_var, integer counters)."""
    g = torch.Generator().manual_seed(seed)
    sd = {}
    for key, shape in torchvision_layout(depth).items():
        if key.endswith("num_batches_tracked"):
            sd[key] = torch.tensor(7, dtype=torch.long)
        elif key.endswith("running_var"):
            sd[key] = torch.rand(shape, generator=g) + 0.5
        else:
            sd[key] = torch.randn(shape, generator=g) * 0.05
    return sd


def test_layout_counts():
    # resnet18: stem 6 + 8 blocks x 12 + 3 downsamples x 6 + fc 2 = 122.
    assert len(torchvision_layout(18)) == 122
    # resnet34: 6 + 16 x 12 + 3 x 6 + 2 = 218.
    assert len(torchvision_layout(34)) == 218


@pytest.mark.parametrize("depth,build", [(18, resnet18), (34, resnet34)])
def test_state_dict_keys_and_shapes_match_torchvision(depth, build):
    ours = {k: tuple(v.shape) for k, v in build(num_classes=1000).state_dict().items()}
    assert ours == torchvision_layout(depth)


def test_loads_strictly_and_changes_outputs(tmp_path):
    sd = synthetic_torchvision_state_dict(18)
    x = torch.randn(2, 3, 64, 64, generator=torch.Generator().manual_seed(1))
    model = resnet18().eval()
    before = model(x)
    path = tmp_path / "resnet18.pth"
    torch.save(sd, path)
    load_torchvision_state_dict(model, path)  # from a file, fc ignored
    after = model(x)
    assert not torch.allclose(before, after)
    assert torch.equal(model.conv1.weight, sd["conv1.weight"])
    assert torch.equal(model.layer4[1].bn2.running_var, sd["layer4.1.bn2.running_var"])
    # The exact torchvision key set loads strictly into a net with an fc, giving the same features.
    full = resnet18(num_classes=1000).eval()
    full.load_state_dict(sd, strict=True)
    assert torch.equal(full(x), after)
    assert full.logits(x).shape == (2, 1000)


def test_cut_layer3_ignores_later_stages():
    sd = synthetic_torchvision_state_dict(34)
    model = resnet34(cut="layer3").eval()
    assert not hasattr(model, "layer4")
    load_torchvision_state_dict(model, sd)
    assert torch.equal(model.layer3[5].conv2.weight, sd["layer3.5.conv2.weight"])
    out = model(torch.randn(1, 3, 96, 96))
    assert out.shape == (1, 256, 6, 6)


@pytest.mark.parametrize(
    "size,cut,expected",
    [
        (300, "layer4", 10),
        (300, "layer3", 19),
        (96, "layer3", 6),
        (192, "layer4", 6),
        (96, "layer4", 3),
        (65, "layer3", 5),
    ],
)
def test_feature_size_matches_forward(size, cut, expected):
    # 300 -> 150 -> 75 -> 38 -> 19 -> 10 (each stride-2 step rounds up).
    assert feature_size(size, cut) == expected
    out = resnet18(width=4, cut=cut).eval()(torch.zeros(1, 3, size, size))
    assert out.shape == (1, 16 if cut == "layer3" else 32, expected, expected)


def test_width_scales_channels():
    model = resnet18(width=16)
    assert model.layer1[0].conv1.weight.shape == (16, 16, 3, 3)
    assert model.layer4[0].downsample[0].weight.shape == (128, 64, 1, 1)
    assert model.out_channels == 128


def test_four_channel_load_mean_init():
    sd = synthetic_torchvision_state_dict(18)
    model = resnet18(in_channels=4)
    load_torchvision_state_dict(model, sd)
    w = model.conv1.weight
    assert w.shape == (64, 4, 7, 7)
    assert torch.equal(w[:, :3], sd["conv1.weight"])
    torch.testing.assert_close(w[:, 3], sd["conv1.weight"].mean(dim=1))


def test_four_channel_zero_init_keeps_rgb_outputs():
    sd = synthetic_torchvision_state_dict(18)
    rgb, rgbm = resnet18().eval(), resnet18(in_channels=4).eval()
    load_torchvision_state_dict(rgb, sd)
    load_torchvision_state_dict(rgbm, sd, extra_channel_init="zero")
    g = torch.Generator().manual_seed(2)
    x, mask = torch.randn(1, 3, 64, 64, generator=g), torch.randn(1, 1, 64, 64, generator=g)
    torch.testing.assert_close(rgbm(torch.cat([x, mask], dim=1)), rgb(x))


def test_expand_input_filters_hand_case():
    w = torch.tensor([1.0, 2.0, 6.0]).reshape(1, 3, 1, 1)
    assert expand_input_filters(w, 4).flatten().tolist() == [1.0, 2.0, 6.0, 3.0]
    assert expand_input_filters(w, 4, "zero").flatten().tolist() == [1.0, 2.0, 6.0, 0.0]
    with pytest.raises(ValueError, match="init"):
        expand_input_filters(w, 4, "random")


def test_mismatch_errors():
    sd = synthetic_torchvision_state_dict(18)
    # one line naming both architectures, widths and conv1 shapes
    with pytest.raises(ResNetWeightsError, match=r"holds ResNet-18 of width 64 .*\(64, 3, 7, 7\).* ResNet-18 of "
                                                 r"width 32 .*\(32, 3, 7, 7\).*[1-9]\d* of another shape"):
        load_torchvision_state_dict(resnet18(width=32), sd)
    missing = {k: v for k, v in sd.items() if k != "layer2.0.downsample.0.weight"}
    with pytest.raises(ResNetWeightsError, match="missing layer2.0.downsample.0.weight .*1 missing"):
        load_torchvision_state_dict(resnet18(), missing)
    with pytest.raises(ResNetWeightsError, match=r"holds ResNet-34 .* ResNet-18 .*[1-9]\d* unexpected"):
        load_torchvision_state_dict(resnet18(), synthetic_torchvision_state_dict(34))


def test_bad_file_errors(tmp_path):
    with pytest.raises(ResNetWeightsError, match="no weights file"):
        load_torchvision_state_dict(resnet18(), tmp_path / "absent.pth")
    junk = tmp_path / "junk.pth"
    junk.write_bytes(b"not a torch file")
    with pytest.raises(ResNetWeightsError, match="not a readable"):
        load_torchvision_state_dict(resnet18(), junk)


def test_bad_construction_errors():
    with pytest.raises(ValueError, match="cut"):
        resnet18(cut="layer2")
    with pytest.raises(ValueError, match="in_channels"):
        resnet18(in_channels=5)
    with pytest.raises(ValueError, match="fc head"):
        resnet18(cut="layer3", num_classes=10)

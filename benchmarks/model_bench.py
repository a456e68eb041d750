"""Training throughput and inference latency of the CIL++ presets.

Training: forward + action and attention losses + backward + grad clip + AdamW step on a fixed
random batch (3 cameras), reported as samples/s. Inference: batch 1, ``torch.no_grad``, eval mode,
ms per step. Uses CUDA when available. The paper preset is slow on a CPU, so it runs only a few
steps (``--paper-steps``). Figures are medians over the timed steps.

    python benchmarks/model_bench.py [--batch 16] [--steps 10] [--paper-steps 3] [--candidates]

``--candidates`` also measures the CPU-preset candidates considered in ``model/presets.py``.
Last line: a JSON object with metric ``cpu_preset_train_samples_per_s`` and baseline = the paper
preset's samples/s measured in the same run.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import torch

from model.cilpp import CILpp, CILppConfig, token_grid
from model.losses import action_loss, attention_loss
from model.presets import PRESETS

CANDIDATES = {
    "r18-w64-l4-96px-d512": CILppConfig(
        backbone_depth=18, backbone_width=64, backbone_cut="layer4", image_size=(96, 96), d_model=512
    ),
    "r18-w16-l4-192px-d256": CILppConfig(
        backbone_depth=18,
        backbone_width=16,
        backbone_cut="layer4",
        image_size=(192, 192),
        d_model=256,
        ffn_dim=1024,
        mlp_dims=(256, 256),
    ),
    "r18-w16-l3-96px-d128": CILppConfig(
        backbone_depth=18,
        backbone_width=16,
        backbone_cut="layer3",
        image_size=(96, 96),
        d_model=128,
        ffn_dim=512,
        mlp_dims=(256, 256),
    ),
    "r18-w32-l3-96px-d128": CILppConfig(
        backbone_depth=18,
        backbone_width=32,
        backbone_cut="layer3",
        image_size=(96, 96),
        d_model=128,
        ffn_dim=512,
        mlp_dims=(256, 256),
    ),
}


def _sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize()


def _batch(config: CILppConfig, batch: int, device: torch.device, seed: int = 0) -> dict:
    g = torch.Generator().manual_seed(seed)
    h, w = config.image_size
    k = config.n_cameras
    target = torch.rand(batch, config.n_tokens, generator=g)
    out = {
        "images": torch.randn(batch, k, 3, h, w, generator=g),
        "speed": torch.rand(batch, generator=g),
        "command_onehot": torch.eye(config.n_commands)[torch.randint(config.n_commands, (batch,), generator=g)],
        "actions": torch.rand(batch, 2, generator=g) * 2 - 1,
        "att_target": target / target.sum(dim=1, keepdim=True),
    }
    if config.mask_mode != "none":
        out["masks"] = (torch.rand(batch, k, h, w, generator=g) > 0.5).float()
    return {name: t.to(device) for name, t in out.items()}


def train_samples_per_s(config: CILppConfig, batch: int, steps: int, device: torch.device) -> float:
    """Samples/s of full training steps: batch / median step time (1 warm-up step not timed).

    The median keeps the figure stable when other processes share the cores for a while.
    """
    torch.manual_seed(0)
    model = CILpp(config).to(device).train()
    opt = torch.optim.AdamW(model.parameters(), lr=1e-4)
    data = _batch(config, batch, device)

    def step() -> None:
        actions, attentions = model(data["images"], data["speed"], data["command_onehot"], data.get("masks"))
        loss = action_loss(actions, data["actions"]) + 10.0 * attention_loss(
            attentions[-1], data["att_target"], check_target=False
        )
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()

    step()
    _sync(device)
    times = []
    for _ in range(steps):
        start = time.perf_counter()
        step()
        _sync(device)
        times.append(time.perf_counter() - start)
    return batch / statistics.median(times)


def inference_ms(config: CILppConfig, steps: int, device: torch.device) -> float:
    """Median milliseconds per batch-1 forward pass in eval mode without gradients (1 warm-up)."""
    torch.manual_seed(0)
    model = CILpp(config).to(device).eval()
    data = _batch(config, 1, device)
    with torch.no_grad():
        model(data["images"], data["speed"], data["command_onehot"], data.get("masks"))
        _sync(device)
        times = []
        for _ in range(steps):
            start = time.perf_counter()
            model(data["images"], data["speed"], data["command_onehot"], data.get("masks"))
            _sync(device)
            times.append(time.perf_counter() - start)
    return 1000.0 * statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batch", type=int, default=16, help="training batch size")
    parser.add_argument("--steps", type=int, default=10, help="timed training steps, cpu preset")
    parser.add_argument("--paper-steps", type=int, default=3, help="timed training steps, paper preset")
    parser.add_argument("--infer-steps", type=int, default=20, help="timed inference steps (paper: /4)")
    parser.add_argument("--candidates", action="store_true", help="also measure the cpu-preset candidates")
    args = parser.parse_args()
    device = torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if device.type == "cuda":
        torch.backends.cudnn.benchmark = True

    rows = []
    runs = [("paper", PRESETS["paper"].model, args.paper_steps), ("cpu", PRESETS["cpu"].model, args.steps)]
    if args.candidates:
        runs += [(name, cfg, args.steps) for name, cfg in CANDIDATES.items()]
    for name, cfg, steps in runs:
        sps = train_samples_per_s(cfg, args.batch, steps, device)
        infer_steps = max(2, args.infer_steps // 4) if name == "paper" else args.infer_steps
        ms = inference_ms(cfg, infer_steps, device)
        rows.append((name, cfg, sps, ms))

    print(f"device: {device}, torch threads: {torch.get_num_threads()}, batch {args.batch}, 3 cameras")
    print(f"{'config':<24} {'image':>8} {'grid':>6} {'d':>5} {'params':>10} {'train samples/s':>16} {'infer ms':>9}")
    for name, cfg, sps, ms in rows:
        h, w = token_grid(cfg)
        n_params = sum(p.numel() for p in CILpp(cfg).parameters())
        image = f"{cfg.image_size[0]}x{cfg.image_size[1]}"
        print(f"{name:<24} {image:>8} {f'{h}x{w}':>6} {cfg.d_model:>5} {n_params:>10} {sps:>16.2f} {ms:>9.1f}")

    by_name = {name: (sps, ms) for name, _, sps, ms in rows}
    value, baseline = by_name["cpu"][0], by_name["paper"][0]
    result = {
        "metric": "cpu_preset_train_samples_per_s",
        "value": round(value, 3),
        "unit": "samples/s",
        "baseline": round(baseline, 3),
        "ratio": round(value / baseline, 3),
        "device": str(device),
        "batch": args.batch,
        "cpu_preset_infer_ms": round(by_name["cpu"][1], 2),
        "paper_preset_infer_ms": round(by_name["paper"][1], 2),
    }
    print(json.dumps(result))


if __name__ == "__main__":
    main()

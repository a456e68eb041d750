"""Data pipeline rates at the CPU training resolution: collection frames/s, loader samples/s.

1. Collection: ``harness.data.collect`` with the expert driving town01 (busy), rendering the three
   cameras (RGB + segmentation + depth) at the cpu preset's image size and writing the PNGs and
   rows; frames per second of wall time (SUMO start, route planning and episode writes included;
   the renderer's one-off scene load and numba compilation are excluded by a warm-up episode).
2. Loader: ``model.dataset.DrivingDataset`` batches of the cpu preset's batch size through a
   ``torch.utils.data.DataLoader`` (shuffled), from the memory-mapped cache (the value) and by
   decoding the PNGs and computing M / f(M) per sample (the baseline), ``num_workers`` 0 and 1.
   The cache build time is reported too.
3. Augmentation (``model.augment``, albumentations): the cached loader with the photometric
   augmentation on (``cache_aug_w0`` / ``cache_aug_w1``), the augmentation's own ms per 3-camera
   sample, and beside it the ms per sample of the cpu preset's training step (``train_step``, bf16,
   one thread, batch 32 of these samples) that it runs next to in training.

Usage: python benchmarks/data_bench.py [--hours 0.01] [--batches 20] [--data DIR]
The last line is a JSON object: metric loader_samples_per_s (cached, best of the worker counts),
baseline the PNG-decoding loader's samples/s (best of the worker counts), ratio = value / baseline,
collect_frames_per_s, and the individual figures.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
import time
from pathlib import Path


def _loader_rate(ds, batch_size: int, workers: int, batches: int) -> float:
    import torch

    g = torch.Generator().manual_seed(0)
    dl = torch.utils.data.DataLoader(ds, batch_size=batch_size, shuffle=True, num_workers=workers, generator=g,
                                     persistent_workers=False)  # fmt: skip
    it = iter(dl)
    next(it)  # worker start-up and first maps are not what is measured
    t0 = time.perf_counter()
    n = 0
    for _ in range(batches):
        try:
            b = next(it)
        except StopIteration:
            it = iter(dl)
            b = next(it)
        n += b["images"].shape[0]
    return n / (time.perf_counter() - t0)


def _augment_and_step_ms(ds, batches: int) -> tuple[float, float]:
    """(ms per sample of the augmentation alone, ms per sample of the cpu preset's training step) on
    the same cached samples, one thread, interleaved."""
    import numpy as np
    import torch

    from sumodrive.model.augment import PhotometricAugment
    from sumodrive.model.cilpp import CILpp
    from sumodrive.model.presets import CPU
    from sumodrive.model.train import prepare_for_training, train_step

    torch.set_num_threads(1)
    aug = PhotometricAugment(0)
    n = min(len(ds), CPU.batch_size)
    raw = [ds.arrays(i)["images"] for i in range(n)]
    aug(raw[0], 0, "warm", 0)
    batch = torch.utils.data.default_collate([ds[i] for i in range(n)])
    torch.manual_seed(0)
    model = prepare_for_training(CILpp(CPU.model).train(), CPU)
    opt = torch.optim.AdamW(model.parameters(), lr=CPU.lr)
    for _ in range(2):
        train_step(model, opt, batch, CPU, 10.0, torch.device("cpu"), False)
    a, t = [], []
    for r in range(max(3, batches // 4)):
        t0 = time.perf_counter()
        for i, img in enumerate(raw):
            aug(img, r, "bench", i)
        a.append((time.perf_counter() - t0) / n)
        t0 = time.perf_counter()
        train_step(model, opt, batch, CPU, 10.0, torch.device("cpu"), False)
        t.append((time.perf_counter() - t0) / n)
    return float(np.median(a)) * 1e3, float(np.median(t)) * 1e3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hours", type=float, default=0.01, help="simulated hours to collect (default 0.01 = 36 s)")
    ap.add_argument("--batches", type=int, default=20, help="batches timed per loader setting")
    ap.add_argument("--data", help="keep the collection here (default: a temporary folder)")
    args = ap.parse_args()

    from sumodrive.harness.data.collect import CollectConfig, collect
    from sumodrive.model.dataset import DrivingDataset
    from sumodrive.model.presets import CPU

    size = CPU.image_size[0]
    tmp = Path(tempfile.mkdtemp(prefix="data_bench_"))
    data = Path(args.data) if args.data else tmp / "DATA"
    try:
        # warm-up: scene load, numba compilation, map parsing
        collect(CollectConfig("town01", "busy", ("ClearNoon",), 0.0003, tmp / "warm", seed=99, image_size_px=size,
                              progress=False))  # fmt: skip
        t0 = time.perf_counter()
        m = collect(CollectConfig("town01", "busy", ("ClearNoon", "WetNoon"), args.hours, data, seed=0,
                                  noise_injection=0.2, image_size_px=size, progress=False))  # fmt: skip
        collect_s = time.perf_counter() - t0
        collect_fps = m["frames"] / collect_s
        bytes_total = sum(p.stat().st_size for p in (data / "episodes").rglob("*") if p.is_file())
        per_hour_gb = bytes_total / m["hours"] / 1e9

        t0 = time.perf_counter()
        cached = DrivingDataset(data, image_size=CPU.image_size, grid=CPU.token_grid, progress=False)
        cache_build_s = time.perf_counter() - t0
        png = DrivingDataset(data, image_size=CPU.image_size, grid=CPU.token_grid, source="png")
        from sumodrive.model.augment import PhotometricAugment

        augmented = DrivingDataset(data, image_size=CPU.image_size, grid=CPU.token_grid, progress=False,
                                   augment=PhotometricAugment(0))  # fmt: skip
        rates = {}
        for name, ds in (("cache", cached), ("cache_aug", augmented), ("png", png)):
            for workers in (0, 1):
                batches = args.batches if name != "png" else max(2, args.batches // 4)
                rates[f"{name}_w{workers}"] = _loader_rate(ds, CPU.batch_size, workers, batches)
        aug_ms, step_ms = _augment_and_step_ms(cached, args.batches)
        kb = bytes_total / m["frames"] / 1e3
        print(f"collected {m['frames']} frames ({m['episodes']} episodes) at {size}x{size} in {collect_s:.1f} s: "
              f"{collect_fps:.1f} frames/s; {kb:.1f} kB/frame = {per_hour_gb:.2f} GB/h")  # fmt: skip
        print(f"cache build: {cache_build_s:.1f} s ({m['frames'] / cache_build_s:.1f} frames/s)")
        for k, v in rates.items():
            print(f"loader {k:12s}: {v:8.1f} samples/s (batch {CPU.batch_size})")
        print(f"augmentation: {aug_ms:.2f} ms per 3-camera sample; the cpu preset's training step: {step_ms:.2f} ms "
              f"per sample (augmentation / step = {aug_ms / step_ms:.2f})")  # fmt: skip
        value = max(rates["cache_w0"], rates["cache_w1"])
        baseline = max(rates["png_w0"], rates["png_w1"])
        print(
            json.dumps(
                {
                    "metric": "loader_samples_per_s",
                    "value": round(value, 1),
                    "unit": "samples/s",
                    "baseline": round(baseline, 1),
                    "ratio": round(value / baseline, 2),
                    "baseline_meaning": "the same DrivingDataset decoding PNGs and computing M, f(M) per sample",
                    "collect_frames_per_s": round(collect_fps, 2),
                    "collect_gb_per_hour": round(per_hour_gb, 2),
                    "cache_build_frames_per_s": round(m["frames"] / cache_build_s, 1),
                    "augment_ms_per_sample": round(aug_ms, 3),
                    "train_step_ms_per_sample": round(step_ms, 3),
                    "image_size_px": size,
                    "batch_size": CPU.batch_size,
                    **{f"loader_{k}": round(v, 1) for k, v in rates.items()},
                }
            )
        )
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()

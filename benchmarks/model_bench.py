"""Training throughput and inference latency of the CIL++ presets.

Training: forward + action and attention losses + backward + grad clip + AdamW step on a fixed
random batch (3 cameras), reported as samples/s. Inference: batch 1, ``torch.no_grad``, eval mode,
ms per step. Uses CUDA when available. The paper preset is slow on a CPU, so it runs only a few
steps (``--paper-steps``). Figures are medians over the timed steps.

    python benchmarks/model_bench.py [--batch 16] [--steps 10] [--paper-steps 3] [--candidates]
    python benchmarks/model_bench.py --policy-only [--policy-steps 60] [--policy-reps 5] [--policy-threads 1]

``--candidates`` also measures the CPU-preset candidates considered in ``model/presets.py``.

    python benchmarks/model_bench.py --train-paths [--steps 10] [--train-threads 1]

compares the cpu preset's training step (``model.train.train_step``, batch 32) along the paths of
``TRAIN_PATHS`` -- today's fp32 as the baseline, bf16 autocast, channels-last weights, with every layer's
attention weights materialised (the step before) or only the supervised layer's -- and the levers
that change the network (``LEVERS``: the auxiliary heads, 128 px) on the preset's own path,
interleaved in one run; last line a JSON object with metric ``cpu_train_samples_per_s`` (the cpu
preset's path), baseline = fp32, their ratio, and each lever's samples/s and ratio to the path.
Last line: a JSON object with metric ``cpu_preset_train_samples_per_s`` and baseline = the paper
preset's samples/s measured in the same run.

Policy ms per step (``--policy-only``, or after the training figures unless ``--no-policy``): the
shipped policy's whole ``PolicyAgent.actions`` (the real preprocessing of the three 96 px cameras
+ the forward + the action read-back) on real frames: the first ``--policy-steps`` observations
of quickstart route 0 (rendered, with their speeds and commands), driven by the shipped policy.
Engines, timed interleaved (every observation goes through each in a rotating order, then the
next; ``--policy-reps`` passes): ``eager fp32`` (the plain CIL++ forward under ``no_grad``, the
path before ``model.inference``), ``fast fp32 nojit`` (``InferenceNet`` and the table-lookup
preprocessing), ``fast fp32`` (the default: the same, frozen with TorchScript at the first step),
``fast bf16`` (the option). Printed: median and quartiles of ms per step, the first step's ms
(the freeze included), the speed-up over eager, the max |steer| and |acceleration| differences
from eager over all observations, and whether a second load of each engine repeats its actions
bit for bit. With ``--policy-only`` the last line is a
JSON object with metric ``policy_ms_per_step`` (fast fp32) and baseline = eager fp32.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import torch

from sumodrive.harness.runs.agents import SHIPPED_POLICY
from sumodrive.model.cilpp import CILpp, CILppConfig, token_grid
from sumodrive.model.losses import action_loss, attention_loss
from sumodrive.model.presets import PRESETS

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


#: (name, engine, precision, jit) of ``load_policy_agent``
POLICY_ENGINES = (
    ("eager fp32", "eager", "fp32", False),
    ("fast fp32 nojit", "fast", "fp32", False),
    ("fast fp32", "fast", "fp32", True),
    ("fast bf16", "fast", "bf16", True),
)
#: |action difference| from eager float32 that a float32 engine must stay within
FP32_TOLERANCE = 1e-3


def record_observations(path: str, steps: int) -> list:
    """The first ``steps`` observations of quickstart route 0, seed 0, driven by the policy at
    ``path`` (eager engine): real renders at the checkpoint's resolution, speeds and commands."""
    from sumodrive.harness.core.config import load_suite
    from sumodrive.harness.eval.episode import run_episode
    from sumodrive.model.agent import load_policy_agent
    from sumodrive.render.renderer import renderer_for

    agent = load_policy_agent(path, engine="eager")
    seen: list = []

    class Recorder:
        name = "recorder"

        def sensors(self):
            return agent.sensors()

        def reset(self, info):
            agent.reset(info)

        def act(self, obs):
            seen.append(obs)
            return agent.act(obs)

    suite = load_suite("quickstart")
    run_episode(suite, 0, suite.weathers[0], 0, Recorder(), renderer=renderer_for(suite.town), max_steps=steps)
    return seen


def policy_ms_per_step(path: str, steps: int, reps: int, threads: int = 1) -> dict:
    """{engine: {"ms": [...], "max_d_steer", "max_d_acc", "repeatable"}} (see the module docstring)."""
    from sumodrive.model.agent import load_policy_agent

    observations = record_observations(path, steps)
    torch.set_num_threads(threads)  # after the episode (its agent's reset pins 1 thread)
    agents = {name: load_policy_agent(path, engine=e, precision=p, jit=j) for name, e, p, j in POLICY_ENGINES}
    names = list(agents)
    first_ms = {}
    for n in names:
        start = time.perf_counter()
        agents[n].actions(observations[0])  # the first step: the fast engines freeze their net here
        first_ms[n] = 1000.0 * (time.perf_counter() - start)
    actions = {n: [agents[n].actions(o) for o in observations] for n in names}  # also the warm-up
    again = {n: load_policy_agent(path, engine=e, precision=p, jit=j) for n, e, p, j in POLICY_ENGINES}
    times: dict[str, list[float]] = {n: [] for n in names}
    for rep in range(reps):
        for i, obs in enumerate(observations):
            k = (i + rep) % len(names)
            for n in names[k:] + names[:k]:
                start = time.perf_counter()
                agents[n].actions(obs)
                times[n].append(time.perf_counter() - start)
    ref = actions["eager fp32"]
    out = {}
    for n in names:
        got = actions[n]
        out[n] = {
            "ms": [1000.0 * t for t in times[n]],
            "max_d_steer": max(abs(a[0] - r[0]) for a, r in zip(got, ref, strict=True)),
            "max_d_acc": max(abs(a[1] - r[1]) for a, r in zip(got, ref, strict=True)),
            "repeatable": all(again[n].actions(o) == a for o, a in zip(observations, got, strict=True)),
            "first_ms": first_ms[n],
        }
    out["_jit_same_bits"] = actions["fast fp32"] == actions["fast fp32 nojit"]
    out["_first_obs"] = observations[0]
    out["_n_obs"] = len(observations)
    return out


def closed_loop_ms_per_step(path: str, steps: int, reps: int, first_obs) -> dict[str, list[float]]:
    """{engine: [ms per closed-loop step of each episode]}: quickstart route 0 (up to ``steps``
    steps: observe, render, act, step SUMO, check), eager and fast fp32 episodes alternating. Each
    agent takes one step on ``first_obs`` before its episode, so that the fast engine's one-time
    freeze (the "1st step" column) is not spread over this short episode."""
    from sumodrive.harness.core.config import load_suite
    from sumodrive.harness.core.threads import single_thread
    from sumodrive.harness.eval.episode import run_episode
    from sumodrive.model.agent import load_policy_agent
    from sumodrive.render.renderer import renderer_for

    single_thread()
    suite = load_suite("quickstart")
    renderer = renderer_for(suite.town)
    run_episode(suite, 0, suite.weathers[0], 0, load_policy_agent(path), renderer=renderer, max_steps=5)  # warm-up
    out: dict[str, list[float]] = {"eager fp32": [], "fast fp32": []}
    for rep in range(reps):
        for name in list(out) if rep % 2 == 0 else list(out)[::-1]:
            agent = load_policy_agent(path, engine=name.split()[0])
            agent.actions(first_obs)
            start = time.perf_counter()
            res = run_episode(suite, 0, suite.weathers[0], 0, agent, renderer=renderer, max_steps=steps)
            out[name].append(1000.0 * (time.perf_counter() - start) / res.steps)
    return out


def print_policy(res: dict, threads: int) -> None:
    base = statistics.median(res["eager fp32"]["ms"])
    print(f"\npolicy ms per step: shipped policy, {res['_n_obs']} real 96 px observations x 3 cameras, "
          f"preprocessing + forward, {threads} torch thread(s), interleaved")  # fmt: skip
    print(f"{'engine':<15} {'median ms':>10} {'p25':>7} {'p75':>7} {'1st step':>9} {'speed-up':>9} "
          f"{'max|d steer|':>13} {'max|d acc|':>11} {'repeatable':>11}")  # fmt: skip
    for name, r in res.items():
        if name.startswith("_"):
            continue
        q = statistics.quantiles(r["ms"], n=4)
        med = statistics.median(r["ms"])
        print(f"{name:<15} {med:>10.2f} {q[0]:>7.2f} {q[2]:>7.2f} {r['first_ms']:>9.1f} {base / med:>8.2f}x "
              f"{r['max_d_steer']:>13.2e} {r['max_d_acc']:>11.2e} {str(r['repeatable']):>11}")  # fmt: skip
    fast = res["fast fp32"]
    ok = max(fast["max_d_steer"], fast["max_d_acc"]) <= FP32_TOLERANCE
    print(f"fast fp32 within the fp32 tolerance {FP32_TOLERANCE:g} of eager: {ok}; "
          f"frozen = not frozen bit for bit: {res['_jit_same_bits']}")  # fmt: skip


#: Training paths compared by ``--train-paths``: (precision, channels_last, all attention weights,
#: attention_fp32); the first (the fp32 path) is the baseline, the cpu preset's own path is the
#: value. The third field: every layer's attention weights materialised (the step before the fused
#: kernel ran the layers the Attention Loss does not read), else only the supervised layer's. The
#: fourth: under bf16, the whole attention block in fp32 (``block``) or only its core (``core``).
TRAIN_PATHS = {"fp32": ("fp32", False, False, "block"), "fp32, all weights (before)": ("fp32", False, True, "block"),
               "fp32 channels_last": ("fp32", True, False, "block"), "bf16": ("bf16", False, False, "block"),
               "bf16 channels_last, all weights": ("bf16", True, True, "block"),
               "bf16 channels_last, attention block fp32 (before)": ("bf16", True, False, "block"),
               "bf16 channels_last, attention core fp32": ("bf16", True, False, "core")}  # fmt: skip


#: Levers that change the network, each timed on the cpu preset's own path beside it (issue 25:
#: "levers that change the network report their own cost"): the auxiliary segmentation and depth
#: heads of ``train --aux-weight 0.5`` (their labels in the batch, their losses in the step), and
#: 128 px cameras instead of 96 (an 8 x 8 token grid instead of 6 x 6).
#: Each lever: (fields of the preset, fields of its model) that it changes.
LEVERS = {"cpu preset + auxiliary heads (--aux-weight 0.5)": ({"aux_weight": 0.5}, {}),
          "cpu preset at 128 px": ({}, {"image_size": (128, 128)})}  # fmt: skip


def _loader_batch(cfg: CILppConfig, batch: int, device: torch.device, labels: bool = False) -> dict:
    """A fixed random batch shaped as the training loader gives it (``labels``: with the
    segmentation and depth labels the auxiliary heads learn from, at 4x the token grid)."""
    from sumodrive.model.dense import SEG_CLASSES

    d = _batch(cfg, batch, device)
    out = {"images": d["images"], "speed": d["speed"], "command": d["command_onehot"], "action": d["actions"],
           "target": d["att_target"]}  # fmt: skip
    if labels:
        g = torch.Generator().manual_seed(1)
        gh, gw = token_grid(cfg)
        shape = (batch, cfg.n_cameras, 4 * gh, 4 * gw)
        out["seg"] = torch.randint(SEG_CLASSES, shape, generator=g).to(device)
        out["depth"] = torch.rand(shape, generator=g).to(device)
    return out


def train_paths_samples_per_s(batch: int, steps: int, threads: int) -> dict[str, list[float]]:
    """Seconds per training step of the cpu preset through ``model.train.train_step`` (the real
    step of ``sumodrive train``: forward in the path's precision, fp32 losses, backward, clip,
    AdamW) for each of ``TRAIN_PATHS`` and then ``LEVERS`` (on the preset's own path), on one fixed
    random batch of loader-shaped tensors per network, each path its own identically initialised
    model; timed interleaved (a rotating order per round), after 2 untimed steps each."""
    from dataclasses import replace

    from sumodrive.model.train import aux_heads, prepare_for_training, train_step

    torch.set_num_threads(threads)
    base = PRESETS["cpu"]
    device = torch.device("cpu")
    plans = {name: (replace(base, precision=precision, channels_last=channels_last, attention_fp32=attention_fp32),
                    all_attention)
             for name, (precision, channels_last, all_attention, attention_fp32) in TRAIN_PATHS.items()}  # fmt: skip
    for name, (preset_change, model_change) in LEVERS.items():
        plans[name] = (replace(base, model=replace(base.model, **model_change), **preset_change), False)
    jobs = {}
    for name, (preset, all_attention) in plans.items():
        torch.manual_seed(0)
        model = CILpp(preset.model).train()
        heads = aux_heads(model, preset, device)
        model = prepare_for_training(model, preset)
        params = list(model.parameters()) + (list(heads.parameters()) if heads is not None else [])
        opt = torch.optim.AdamW(params, lr=preset.lr, weight_decay=preset.weight_decay)
        data = _loader_batch(preset.model, batch, device, labels=heads is not None)
        jobs[name] = (model, opt, preset, all_attention, heads, data)
        for _ in range(2):
            train_step(model, opt, data, preset, 10.0, device, False, heads=heads, all_attention=all_attention)
    times: dict[str, list[float]] = {name: [] for name in jobs}
    names = list(jobs)
    for i in range(steps):
        for name in names[i % len(names) :] + names[: i % len(names)]:
            model, opt, preset, all_attention, heads, data = jobs[name]
            t0 = time.perf_counter()
            train_step(model, opt, data, preset, 10.0, device, False, heads=heads, all_attention=all_attention)
            times[name].append(time.perf_counter() - t0)
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batch", type=int, default=16, help="training batch size")
    parser.add_argument("--steps", type=int, default=10, help="timed training steps, cpu preset")
    parser.add_argument("--paper-steps", type=int, default=3, help="timed training steps, paper preset")
    parser.add_argument("--infer-steps", type=int, default=20, help="timed inference steps (paper: /4)")
    parser.add_argument("--candidates", action="store_true", help="also measure the cpu-preset candidates")
    parser.add_argument("--policy-only", action="store_true", help="only the shipped policy's ms per step")
    parser.add_argument("--no-policy", action="store_true", help="skip the shipped policy's ms per step")
    parser.add_argument("--policy-steps", type=int, default=60, help="recorded observations (quickstart route 0)")
    parser.add_argument("--policy-reps", type=int, default=5, help="timed passes over the observations")
    parser.add_argument("--policy-threads", type=int, default=1, help="torch threads (episodes run with 1)")
    parser.add_argument("--train-paths", action="store_true", help="cpu-preset training step: fp32 against bf16 "
                        "autocast and channels_last (model.train.train_step), interleaved")  # fmt: skip
    parser.add_argument("--train-threads", type=int, default=1, help="torch threads for --train-paths")
    parser.add_argument("--closed-loop", type=int, default=0, metavar="REPS",
                        help="with --policy-only: ms per whole closed-loop step too, REPS episodes each")  # fmt: skip
    args = parser.parse_args()
    if args.train_paths:
        batch = PRESETS["cpu"].batch_size
        times = train_paths_samples_per_s(batch, args.steps, args.train_threads)
        sps = {name: batch / statistics.median(v) for name, v in times.items()}
        base = sps["fp32"]
        print(f"cpu preset training step, batch {batch}, {args.train_threads} thread(s), {args.steps} timed steps each")
        cpu = PRESETS["cpu"]
        adopted = next(n for n, path in TRAIN_PATHS.items()
                       if path == (cpu.precision, cpu.channels_last, False, cpu.attention_fp32))  # fmt: skip
        for name, v in sps.items():
            of_path = f"  ({v / sps[adopted]:.2f} of the preset's path)" if name in LEVERS else ""
            print(f"  {name:<50} {v:7.1f} samples/s  x{v / base:.2f}{of_path}")
        old_fp32 = sps["fp32, all weights (before)"]
        print(json.dumps({"metric": "cpu_train_samples_per_s", "value": round(sps[adopted], 2), "unit": "samples/s",
                          "path": adopted, "baseline": round(base, 2),
                          "baseline_path": "fp32 eager, the same step (fused attention where no weights are read)",
                          "ratio": round(sps[adopted] / base, 3),
                          "ratio_to_fp32_all_weights": round(sps[adopted] / old_fp32, 3),
                          "paths": {k: round(v, 2) for k, v in sps.items() if k not in LEVERS},
                          "levers": {k: {"samples_per_s": round(v, 2), "ratio_to_path": round(v / sps[adopted], 3)}
                                     for k, v in sps.items() if k in LEVERS}}))  # fmt: skip
        return
    if args.policy_only:
        res = policy_ms_per_step(str(SHIPPED_POLICY), args.policy_steps, args.policy_reps, args.policy_threads)
        print_policy(res, args.policy_threads)
        if args.closed_loop:
            loop = closed_loop_ms_per_step(str(SHIPPED_POLICY), 150, args.closed_loop, res["_first_obs"])
            print("closed-loop ms per step (quickstart route 0, render + SUMO + policy, 1 thread): "
                  + ", ".join(f"{n} {statistics.median(v):.1f} (episodes {', '.join(f'{x:.1f}' for x in v)})"
                              for n, v in loop.items()))  # fmt: skip
        value, baseline = statistics.median(res["fast fp32"]["ms"]), statistics.median(res["eager fp32"]["ms"])
        print(json.dumps({
            "metric": "policy_ms_per_step", "value": round(value, 3), "unit": "ms", "baseline": round(baseline, 3),
            "ratio": round(baseline / value, 3), "device": "cpu", "threads": args.policy_threads,
            "max_abs_action_diff": max(res["fast fp32"]["max_d_steer"], res["fast fp32"]["max_d_acc"]),
            "bf16_ms_per_step": round(statistics.median(res["fast bf16"]["ms"]), 3),
            "bf16_max_abs_action_diff": max(res["fast bf16"]["max_d_steer"], res["fast bf16"]["max_d_acc"]),
        }))  # fmt: skip
        return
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
    if not args.no_policy:
        res = policy_ms_per_step(str(SHIPPED_POLICY), args.policy_steps, args.policy_reps, args.policy_threads)
        print_policy(res, args.policy_threads)
        result["policy_ms_per_step"] = round(statistics.median(res["fast fp32"]["ms"]), 3)
        result["policy_ms_per_step_eager"] = round(statistics.median(res["eager fp32"]["ms"]), 3)
        result["policy_max_abs_action_diff"] = max(res["fast fp32"]["max_d_steer"], res["fast fp32"]["max_d_acc"])
    print(json.dumps(result))


if __name__ == "__main__":
    main()

"""The ``--device`` option of checkpoint agents and training: ``cpu``, ``cuda``, ``cuda:N`` or ``auto``.

``check_device_spec`` validates the spelling without importing torch (the CLI and the runner call
it before anything heavy); ``resolve_device`` turns a spec into the concrete ``torch.device`` of
this machine (``auto`` = ``cuda`` when CUDA is available, else ``cpu``; ``cuda`` = the current
CUDA device, ``cuda:0`` unless changed) and refuses a CUDA device the machine does not have with a
one-line :class:`SumodriveError` naming the fix.
"""

from __future__ import annotations

import re

from sumodrive.harness.core.errors import SumodriveError

DEVICE_FORMS = "cpu, cuda, cuda:N or auto"
_SPEC = re.compile(r"^(cpu|auto|cuda(:\d+)?)$")


def check_device_spec(spec: str) -> str:
    """``spec`` stripped and lower-cased if it is one of :data:`DEVICE_FORMS`; else a SumodriveError."""
    s = str(spec).strip().lower()
    if not _SPEC.match(s):
        raise SumodriveError(f"--device must be {DEVICE_FORMS}; got {spec!r}")
    return s


def resolve_device(spec: str = "cpu"):
    """The ``torch.device`` that ``spec`` names on this machine (see the module docstring)."""
    import torch

    s = check_device_spec(spec)
    if s == "cpu":
        return torch.device("cpu")
    if s == "auto":
        if not torch.cuda.is_available():
            return torch.device("cpu")
        s = "cuda"
    if not torch.cuda.is_available():
        build = f"torch {torch.__version__}" + ("" if torch.version.cuda else ", a build without CUDA")
        raise SumodriveError(
            f"--device {s}: CUDA is not available on this machine ({build}); use --device cpu (or auto), "
            "or install a CUDA build of torch on a machine with an NVIDIA GPU"
        )
    index = torch.cuda.current_device() if s == "cuda" else int(s.partition(":")[2])
    count = torch.cuda.device_count()
    if index >= count:
        raise SumodriveError(
            f"--device {s}: this machine has {count} CUDA device(s) (cuda:0..cuda:{count - 1}); pick one of them"
        )
    return torch.device("cuda", index)


def exact_cuda_math(device) -> None:
    """On a CUDA device: float32 convolutions and matmuls in full float32 (no TF32), and cuDNN's
    deterministic algorithms without autotuning, so that a policy's actions stay within float32
    rounding of the CPU's and repeat bit for bit. Does nothing for the CPU."""
    import torch

    if getattr(device, "type", str(device)) != "cuda":
        return
    torch.backends.cudnn.benchmark = False
    torch.backends.cudnn.deterministic = True
    torch.backends.cudnn.allow_tf32 = False
    torch.backends.cuda.matmul.allow_tf32 = False

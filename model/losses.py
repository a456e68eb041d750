"""Training losses of CIL++ with attention guidance.

* :func:`action_loss` — L1 on (steer, acceleration), weighted 0.5 / 0.5, batch mean.
* :func:`attention_loss` — KL(target ‖ attention) between a saliency distribution over the N
  tokens and a layer's attention averaged over heads (done by the model) and query rows (here).

The target itself comes from :func:`model.masks.attention_target` (masks → token grid → camera-major
distribution), in the same token order as :func:`model.cilpp.flatten_camera_major`.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

#: Weights of |Δsteer| and |Δacceleration| in the action loss (paper: λ_s = λ_acc = 0.5).
ACTION_WEIGHTS = (0.5, 0.5)


def action_loss(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean over the batch of 0.5·|Δsteer| + 0.5·|Δacc|.

    pred, target: (B, 2) with columns (steer, acceleration). Returns a scalar.
    """
    if pred.ndim != 2 or pred.shape[1] != 2 or pred.shape != target.shape:
        raise ValueError(
            f"pred and target must both be (B, 2) (steer, acceleration); got {tuple(pred.shape)} "
            f"and {tuple(target.shape)}"
        )
    diff = (pred - target).abs()  # (B, 2)
    return (ACTION_WEIGHTS[0] * diff[:, 0] + ACTION_WEIGHTS[1] * diff[:, 1]).mean()


def attention_loss(
    attention: torch.Tensor, target: torch.Tensor, eps: float = 1e-12, check_target: bool = True
) -> torch.Tensor:
    """KL(target ‖ a), batch mean, where a = the attention averaged over query rows.

    attention: (B, N, N) head-averaged attention of one layer (rows = queries sum to 1).
    target: (B, N) a distribution over the N tokens per sample (sums to 1), or all zeros for a
      sample with nothing salient (it then contributes 0, but still counts in the batch mean).
    Returns Σ_b Σ_j t_bj (log t_bj − log(a_bj + eps)) / B with 0·log 0 = 0, which equals
    ``F.kl_div(torch.log(a + eps), t, reduction="batchmean")``.
    ``check_target`` verifies the target's sums (one device sync); pass False in hot loops.
    """
    if attention.ndim != 3 or attention.shape[1] != attention.shape[2]:
        raise ValueError(f"attention must be (B, N, N), got {tuple(attention.shape)}")
    b, n, _ = attention.shape
    if tuple(target.shape) != (b, n):
        raise ValueError(f"target must be (B, N) = ({b}, {n}), got {tuple(target.shape)}")
    if check_target:
        sums = target.sum(dim=1)
        ok = (torch.isclose(sums, torch.ones_like(sums), atol=1e-3) | (sums == 0)) & (target >= 0).all(dim=1)
        if not bool(ok.all()):
            raise ValueError(
                "each target row must be non-negative and sum to 1 (or be all zero); build it with "
                "sumodrive.model.masks.attention_target"
            )
    a = attention.mean(dim=1)  # (B, N): mean over query rows
    return F.kl_div(torch.log(a + eps), target, reduction="batchmean")

"""Layer 4: judging a drive — the closed loop (``loop``), one evaluation episode (``episode``), its
checks (``checks``) built from the criteria (``criteria/``), scoring profiles (``profiles``) and the
scores (``scoring``)."""

from harness.eval.checks import EpisodeChecks
from harness.eval.episode import EpisodeResult, StepLog, run_episode, trajectory_sha256
from harness.eval.loop import Episode, LoopStep, Rig, run_loop
from harness.eval.profiles import PROFILES, SCORING_VERSIONS, ScoringProfile, get_profile
from harness.eval.scoring import score_episode

__all__ = [
    "PROFILES", "SCORING_VERSIONS", "Episode", "EpisodeChecks", "EpisodeResult", "LoopStep", "Rig",
    "ScoringProfile", "StepLog", "get_profile", "run_episode", "run_loop", "score_episode", "trajectory_sha256",
]  # fmt: skip

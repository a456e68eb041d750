"""Layer 4: judging a drive — the closed loop (``loop``), one evaluation episode (``episode``), its
checks (``checks``) built from the criteria (``criteria/``), scoring profiles (``profiles``) and the
scores (``scoring``).

The public names below are loaded on first use (PEP 562), so that importing one light module of
the package (the CLI reads ``profiles.SCORING_VERSIONS`` to build its parser) does not import the
loop, SUMO and pandas with it."""

from importlib import import_module

_API = {
    "EpisodeChecks": "harness.eval.checks",
    "EpisodeResult": "harness.eval.episode",
    "PreparedEpisode": "harness.eval.episode",
    "StepLog": "harness.eval.episode",
    "episode_result": "harness.eval.episode",
    "prepare_episode": "harness.eval.episode",
    "run_episode": "harness.eval.episode",
    "trajectory_sha256": "harness.eval.episode",
    "ClosedLoop": "harness.eval.loop",
    "Episode": "harness.eval.loop",
    "LoopStep": "harness.eval.loop",
    "Rig": "harness.eval.loop",
    "run_loop": "harness.eval.loop",
    "PROFILES": "harness.eval.profiles",
    "SCORING_VERSIONS": "harness.eval.profiles",
    "ScoringProfile": "harness.eval.profiles",
    "get_profile": "harness.eval.profiles",
    "score_episode": "harness.eval.scoring",
}
__all__ = sorted(_API)


def __getattr__(name: str):
    if name in _API:
        return getattr(import_module(_API[name]), name)
    raise AttributeError(f"module 'harness.eval' has no attribute {name!r}")

"""Layer 4: judging a drive — the closed loop (``loop``), one evaluation episode (``episode``), its
checks (``checks``) built from the criteria (``criteria/``), scoring profiles (``profiles``) and the
scores (``scoring``).

The public names below are loaded on first use (PEP 562), so that importing one light module of
the package (the CLI reads ``profiles.SCORING_VERSIONS`` to build its parser) does not import the
loop, SUMO and pandas with it."""

from importlib import import_module

_API = {
    "EpisodeChecks": "sumodrive.harness.eval.checks",
    "EpisodeResult": "sumodrive.harness.eval.episode",
    "PreparedEpisode": "sumodrive.harness.eval.episode",
    "StepLog": "sumodrive.harness.eval.episode",
    "episode_result": "sumodrive.harness.eval.episode",
    "prepare_episode": "sumodrive.harness.eval.episode",
    "run_episode": "sumodrive.harness.eval.episode",
    "trajectory_sha256": "sumodrive.harness.eval.episode",
    "ClosedLoop": "sumodrive.harness.eval.loop",
    "Episode": "sumodrive.harness.eval.loop",
    "LoopStep": "sumodrive.harness.eval.loop",
    "Rig": "sumodrive.harness.eval.loop",
    "run_loop": "sumodrive.harness.eval.loop",
    "PROFILES": "sumodrive.harness.eval.profiles",
    "SCORING_VERSIONS": "sumodrive.harness.eval.profiles",
    "ScoringProfile": "sumodrive.harness.eval.profiles",
    "get_profile": "sumodrive.harness.eval.profiles",
    "score_episode": "sumodrive.harness.eval.scoring",
}
__all__ = sorted(_API)


def __getattr__(name: str):
    if name in _API:
        return getattr(import_module(_API[name]), name)
    raise AttributeError(f"module 'harness.eval' has no attribute {name!r}")

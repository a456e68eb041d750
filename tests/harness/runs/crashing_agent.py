"""Test agent: the expert, but it raises on route 1 (``--agent tests.harness.runs.crashing_agent:CrashOnRoute1``)."""

from __future__ import annotations

from sumodrive.harness.agents.expert import ExpertAgent

CRASH_STEP = 5


class CrashOnRoute1(ExpertAgent):
    """Drives like the expert; on route 1 its ``act`` raises at step ``CRASH_STEP``."""

    name = "crash_on_route1"

    def reset(self, info) -> None:
        self._route_id = info.route_id
        self._step = 0
        super().reset(info)

    def act(self, obs):
        if self._route_id == 1 and self._step == CRASH_STEP:
            raise RuntimeError("deliberate crash on route 1")
        self._step += 1
        return super().act(obs)


class DieOnRoute1(CrashOnRoute1):
    """Like ``CrashOnRoute1``, but its process dies (SIGKILL, as a segfault would) instead of raising."""

    name = "die_on_route1"

    def act(self, obs):
        if self._route_id == 1 and self._step == CRASH_STEP:
            import os
            import signal

            os.kill(os.getpid(), signal.SIGKILL)
        return super().act(obs)


class BadOutputOnRoute1(CrashOnRoute1):
    """Like ``CrashOnRoute1``, but at that step its ``act`` returns ``OUTPUT`` instead of raising."""

    name = "bad_output_on_route1"
    OUTPUT: object = None

    def act(self, obs):
        if self._route_id == 1 and self._step == CRASH_STEP:
            return self.OUTPUT
        return super().act(obs)


class NaNSteerOnRoute1(BadOutputOnRoute1):
    from sumodrive.harness.core.types import Control

    OUTPUT = Control(steer=float("nan"), throttle=0.5)


class DictOnRoute1(BadOutputOnRoute1):
    OUTPUT = {"steer": 0.0, "throttle": 1.0, "brake": 0.0}


class NoSensors(ExpertAgent):
    """``sensors()`` returns ``None``."""

    def sensors(self):
        return None


class ExitOnRoute1(CrashOnRoute1):
    """Like ``CrashOnRoute1``, but at that step its ``act`` calls ``sys.exit(3)``."""

    def act(self, obs):
        if self._route_id == 1 and self._step == CRASH_STEP:
            import sys

            sys.exit(3)
        return super().act(obs)


class SlowExpert(ExpertAgent):
    """The expert, 10 ms slower per step (same trajectory): a run that a signal can land in. With
    ``SUMODRIVE_TEST_ENDS`` set to a folder, each episode it drives to its end leaves a file there."""

    name = "slow_expert"
    _route_id = None

    def reset(self, info) -> None:
        self._route_id = info.route_id
        super().reset(info)

    def act(self, obs):
        import time

        time.sleep(0.01)
        return super().act(obs)

    def close(self) -> None:
        import os
        import uuid

        ends = os.environ.get("SUMODRIVE_TEST_ENDS")
        if ends and self._route_id is not None:  # not the runner's probe, which drives nothing
            open(os.path.join(ends, f"{self._route_id}-{os.getpid()}-{uuid.uuid4().hex}"), "w").close()


#: The route of every ``ClosingExpert.close()`` in this process, in order (None: an agent that was
#: never reset, as the runner's probe).
CLOSED: list = []


class ClosingExpert(ExpertAgent):
    """The expert with a ``close()`` that records itself and raises after route 1."""

    name = "closing_expert"
    _route_id = None

    def reset(self, info) -> None:
        self._route_id = info.route_id
        super().reset(info)

    def close(self) -> None:
        CLOSED.append(self._route_id)
        if self._route_id == 1:
            raise RuntimeError("deliberate close failure after route 1")


class SleepOnRoute1(CrashOnRoute1):
    """Like ``CrashOnRoute1``, but at that step its ``act`` never returns (it sleeps for ever)."""

    name = "sleep_on_route1"

    def act(self, obs):
        if self._route_id == 1 and self._step == CRASH_STEP:
            import time

            time.sleep(1e9)
        return super().act(obs)


class LoopOnRoute0(ExpertAgent):
    """The expert, but on route 0 its ``act`` loops for ever at step ``CRASH_STEP`` (pure Python,
    holding the interpreter): a hung agent no signal can interrupt."""

    name = "loop_on_route0"

    def reset(self, info) -> None:
        self._route_id = info.route_id
        self._step = 0
        super().reset(info)

    def act(self, obs):
        if self._route_id == 0 and self._step == CRASH_STEP:
            while True:
                pass
        self._step += 1
        return super().act(obs)


class Holds(ExpertAgent):
    """The expert, but each ``act`` waits while the file named by ``SUMODRIVE_HOLD_FILE`` exists: a
    writer that holds its run folder for as long as a test needs, whatever the machine's load (run
    it with ``--agent-timeout 0``)."""

    name = "holds"

    def act(self, obs):
        import os
        import time

        hold = os.environ.get("SUMODRIVE_HOLD_FILE")
        while hold and os.path.exists(hold):
            time.sleep(0.05)
        return super().act(obs)

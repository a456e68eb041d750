"""Helpers the harness tests share, as fixtures: scripted suites and agents for closed-loop runs."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from sumodrive.harness.core.config import RouteSpec, Suite
from sumodrive.harness.core.types import Control, Sensors
from sumodrive.harness.eval.episode import EpisodeResult


def _make_suite(town, routes, density="empty", protocol="nocrash", timeout="nocrash") -> Suite:
    specs = tuple(RouteSpec(*r) for r in routes)
    return Suite("test", protocol, town, density, ("ClearNoon",), (0,), timeout, specs, Path(__file__))


def _check_scores(r: EpisodeResult) -> None:
    """DS = RC x IS holds for every episode."""
    assert r.driving_score == pytest.approx(r.route_completion * r.infraction_score)


class PathAgent:
    """Follows ``path_xy`` (K, 2) with pure pursuit; ``speed_rule(obs, s_m)`` gives the target speed
    at arc length ``s_m`` along the path (default: a constant ``speed_mps``)."""

    name = "path"

    def __init__(self, path_xy, speed_mps=6.0, speed_rule=None, lookahead_m=4.0):
        self.path = np.asarray(path_xy, float)
        self.cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(self.path, axis=0).T))]
        self.rule = speed_rule or (lambda obs, s: speed_mps)
        self.lookahead_m = lookahead_m

    def sensors(self):
        return Sensors(privileged=True)

    def reset(self, info):
        self.k = 0

    def act(self, obs):
        e = obs.ego
        lo, hi = max(0, self.k - 3), min(len(self.path), self.k + 30)
        self.k = lo + int(np.argmin(np.hypot(*(self.path[lo:hi] - [e.x_m, e.y_m]).T)))
        s = self.cum[self.k] + self.lookahead_m
        tx = np.interp(s, self.cum, self.path[:, 0])
        ty = np.interp(s, self.cum, self.path[:, 1])
        if s > self.cum[-1]:  # beyond the end: straight on
            d = self.path[-1] - self.path[-2]
            d = d / np.linalg.norm(d) * (s - self.cum[-1])
            tx, ty = self.path[-1] + d
        alpha = math.atan2(ty - e.y_m, tx - e.x_m) - e.heading_rad
        alpha = (alpha + math.pi) % (2 * math.pi) - math.pi
        wheel = math.atan2(2 * 2.9 * math.sin(alpha), self.lookahead_m)
        steer = float(np.clip(-wheel / math.radians(35.0), -1, 1))
        err = self.rule(obs, self.cum[self.k]) - obs.speed_mps
        if err >= 0:
            return Control(steer, min(1.0, 0.3 + err), 0.0)
        return Control(steer, 0.0, min(1.0, -0.5 * err))


def _light_state(obs, tls, link):
    s = obs.snapshot
    k = np.nonzero((s.light_tls == tls) & (s.light_link_index == link))[0][0]
    return str(s.light_state[k])


@pytest.fixture(scope="session")
def make_suite():
    """``make_suite(town, routes, density="empty", protocol="nocrash", timeout="nocrash")``: a suite of
    the given ``RouteSpec`` tuples, one weather (ClearNoon), one seed (0)."""
    return _make_suite


@pytest.fixture(scope="session")
def check_scores():
    """``check_scores(result)``: asserts DS = RC x IS."""
    return _check_scores


@pytest.fixture(scope="session")
def path_agent():
    """The ``PathAgent`` class: a privileged pure-pursuit follower of a precomputed path."""
    return PathAgent


@pytest.fixture(scope="session")
def light_state():
    """``light_state(obs, tls, link)``: the state letter of one light link in the observation."""
    return _light_state


@pytest.fixture(scope="session")
def straight_through_light():
    """A town02 route straight through the traffic light of j10.

    town02: j00 (0, 0) -> j10 (70, 0) -> j20 (135, 0); j10 has a traffic light; j01 (0, 95) all-way stop
    """
    return ("j00_j10_1", 20.0, "j10_j20_1", 25.0)

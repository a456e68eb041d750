"""``harness.study.claims``: the paper's Fig. 3 as transcribed, the Welch interval against scipy's own
test, each verdict at its boundary, and the claims a study's rows can test (which ones, in what
order, which are at the paper's condition). The tiny grid's ``claims.csv`` and ``claims.md``,
written by the command itself, are checked in ``test_study.py``."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from sumodrive.harness.study.claims import (
    PAPER_FIG3,
    Group,
    beside_paper,
    claims_frame,
    claims_markdown,
    contrast,
    directional_verdict,
    encoder_verdict,
)
from sumodrive.harness.study.table import COLUMNS

PAPER = ("town02-busy-newweather", "nocrash-town02-busy-newweather", "WetSunset,SoftRainSunset")
TOWN01 = ("town01-busy-newweather", "nocrash-town01-busy-newweather", "WetSunset,SoftRainSunset")


def rows_of(suite, method, hours, recipe, values: dict[int, float], metric_offsets=(0.0, 10.0, 20.0)) -> list[dict]:
    """study.csv rows of one setting: ``values`` seed -> SR (DS and RC offset from it, IS fixed)."""
    out = []
    for seed, sr in values.items():
        row = dict.fromkeys(COLUMNS, "")
        row.update(suite=suite[0], suite_name=suite[1], eval_weathers=suite[2], method=method,
                   att_weight=None if method == "cilpp" else 10.0, hours=hours, weathers="training", recipe=recipe,
                   train_seed=seed, eval_seed=seed, SR=sr, DS=sr + metric_offsets[1], RC=sr + metric_offsets[2],
                   IS=0.5 + sr / 200, round_hours=4.5)  # fmt: skip
        out.append(row)
    return out


def frame_of(*groups: list[dict]) -> pd.DataFrame:
    return pd.DataFrame([r for g in groups for r in g], columns=list(COLUMNS))


def test_the_paper_numbers_are_fig3_with_its_band_as_one_std():
    # the headline numbers (the text and its table) and the 14 h spread the text gives as ± std
    for hours, method, metric, mean in ((2, "cilpp", "SR", 1.33), (2, "att-loss", "SR", 34.0),
                                        (2, "cilpp", "DS", 23.73), (2, "att-loss", "DS", 51.694),
                                        (4, "cilpp", "SR", 16.0), (4, "att-loss", "SR", 65.33),
                                        (4, "cilpp", "DS", 40.4533), (4, "att-loss", "DS", 74.295)):  # fmt: skip
        assert PAPER_FIG3[hours][method][metric][0] == mean
    for method, metric, std in (("cilpp", "SR", 8.08), ("att-loss", "SR", 13.01), ("cilpp", "DS", 4.60),
                                ("att-loss", "DS", 7.84)):  # fmt: skip
        assert PAPER_FIG3[14][method][metric][1] == pytest.approx(std, abs=0.02)
    assert set(PAPER_FIG3) == {2, 4, 6, 8, 14}
    for by_method in PAPER_FIG3.values():
        for values in by_method.values():
            assert set(values) == {"SR", "DS", "RC", "IS"} and all(s >= 0 for _, s in values.values())


@pytest.mark.parametrize("a,b", [((10.0, 14.0, 13.0), (5.0, 9.0, 2.0)), ((1.0, 2.0), (0.0, 7.0, 3.0, 4.0)),
                                 ((50.0, 50.5, 49.0), (48.0, 49.9))])  # fmt: skip
def test_the_interval_is_welchs(a, b):
    diff, low, high = contrast([(1.0, Group("a", a)), (-1.0, Group("b", b))])
    ref = stats.ttest_ind(a, b, equal_var=False).confidence_interval(0.95)
    assert diff == pytest.approx(np.mean(a) - np.mean(b))
    assert (low, high) == pytest.approx((ref.low, ref.high), rel=1e-9)


def test_a_contrast_of_one_run_or_no_spread():
    assert all(math.isnan(x) for x in contrast([(1.0, Group("a", (3.0,))), (-1.0, Group("b", (1.0, 2.0)))])[1:])
    assert contrast([(1.0, Group("a", (3.0, 3.0))), (-1.0, Group("b", (1.0, 1.0)))]) == (2.0, 2.0, 2.0)
    # four groups (the encoder's difference of gains): the variances add, Welch-Satterthwaite's df
    g = [Group(str(i), v) for i, v in enumerate(((5.0, 7.0), (1.0, 2.0, 3.0), (4.0, 4.5), (0.0, 1.0)))]
    diff, low, high = contrast([(1.0, g[0]), (-1.0, g[1]), (-1.0, g[2]), (1.0, g[3])])
    parts = [x.std**2 / x.n for x in g]
    df = sum(parts) ** 2 / sum(p**2 / (x.n - 1) for p, x in zip(parts, g, strict=True))
    assert diff == pytest.approx(6.0 - 2.0 - 4.25 + 0.5)
    assert high - diff == pytest.approx(stats.t.ppf(0.975, df) * math.sqrt(sum(parts)))


def test_the_verdicts_at_their_boundaries():
    assert directional_verdict(5.0, 0.1) == "holds"
    assert directional_verdict(5.0, 0.0).startswith("unclear (within")
    assert directional_verdict(0.0, -3.0) == "does not hold"
    assert directional_verdict(-2.0, -9.0) == "does not hold"
    assert directional_verdict(4.0, math.nan).startswith("unclear (one training run")
    assert encoder_verdict(3.0, 0.5, 5.0) == "larger with the pretrained encoder"
    assert encoder_verdict(-3.0, -5.0, -0.5) == "smaller with the pretrained encoder"
    assert encoder_verdict(1.0, -1.0, 3.0) == "no difference shown"


def test_the_claims_of_a_grid_like_the_studys():
    frame = frame_of(
        rows_of(PAPER, "cilpp", 2, "dagger5", {0: 2.0, 1: 6.0, 2: 4.0}),
        rows_of(PAPER, "att-loss", 2, "dagger5", {0: 30.0, 1: 36.0, 2: 40.0}),
        rows_of(PAPER, "cilpp", 4, "dagger5", {0: 20.0}),
        rows_of(PAPER, "att-loss", 4, "dagger5", {0: 60.0}),
        rows_of(PAPER, "cilpp", 2, "dagger5-scratch", {0: 1.0}),
        rows_of(PAPER, "att-loss", 2, "dagger5-scratch", {0: 11.0}),
        # the training town: no gain at 2 h (the Attention Loss lower on the mean), a wide spread
        rows_of(TOWN01, "cilpp", 2, "dagger5", {0: 40.0, 1: 60.0, 2: 50.0}),
        rows_of(TOWN01, "att-loss", 2, "dagger5", {0: 30.0, 1: 62.0, 2: 49.0}),
    )
    claims = claims_frame(frame, {"dagger5": True, "dagger5-scratch": False})
    assert claims["claim"].tolist() == list(range(1, len(claims) + 1))
    by = {(r["suite"], r["kind"], r["recipe"], r["metric"], str(r["hours"])): r for r in claims.to_dict("records")}
    gain = by[(PAPER[0], "gain", "dagger5", "SR", "2")]
    assert gain["paper_condition"] and gain["paper"] == pytest.approx(34.0 - 1.33)
    assert (gain["a_mean"], gain["b_mean"], gain["a_n"], gain["b_n"]) == pytest.approx((35.333, 4.0, 3, 3), abs=1e-3)
    assert gain["verdict"] == "holds" and gain["ci_low"] > 0
    assert by[(PAPER[0], "gain", "dagger5", "SR", "4")]["verdict"].startswith("unclear (one training run")
    data = by[(PAPER[0], "data", "dagger5", "SR", "2/4")]  # att-loss 2 h against cilpp 4 h
    assert data["diff"] == pytest.approx(35.333 - 20.0, abs=1e-3) and data["paper"] == pytest.approx(34.0 - 16.0)
    is_up = by[(PAPER[0], "more-hours", "dagger5", "IS", "2/4")]
    assert is_up["a"] == "att-loss 4 h" and is_up["paper"] == pytest.approx(0.84 - 0.7163)
    # CIL++'s hours claims once per setting, not once per λ; no IS claim for it
    cil_hours = claims[(claims["kind"] == "more-hours") & (claims["a"].str.startswith("cilpp"))]
    assert sorted(cil_hours["metric"]) == ["DS", "SR"] and (cil_hours["recipe"] == "dagger5").all()
    # the encoder: (35.33 - 4) - (11 - 1), a scratch group of one run
    enc = by[(PAPER[0], "encoder", "dagger5 vs dagger5-scratch", "SR", "2")]
    assert enc["diff"] == pytest.approx(31.333 - 10.0, abs=1e-3) and not enc["paper_condition"]
    assert enc["verdict"].startswith("unclear (one training run") and math.isnan(enc["paper"])
    # the other suite: our question (no paper number), and a gain that is not there does not hold
    other = by[(TOWN01[0], "gain", "dagger5", "SR", "2")]
    assert not other["paper_condition"] and math.isnan(other["paper"]) and other["verdict"] == "does not hold"
    assert by[(TOWN01[0], "gain", "dagger5", "DS", "2")]["verdict"] == "does not hold"
    assert not any(k[1] == "encoder" for k in by if k[0] == TOWN01[0])  # no scratch cells there

    side = beside_paper(frame)
    row = side[(side["hours"] == 2) & (side["recipe"] == "dagger5") & (side["metric"] == "SR")].iloc[0]
    assert (row["paper_cilpp"], row["paper_att_loss"]) == ("1.3 ± 1.2", "34.0 ± 9.2")
    assert (row["cilpp"], row["att_loss"]) == ("4.0 ± 2.0 (n=3)", "35.3 ± 5.0 (n=3)")
    assert len(side) == 3 * 4  # (2 h, 4 h, 2 h scratch) x 4 metrics

    md = claims_markdown(frame, claims, "spec.yaml")
    assert md.startswith("# spec.yaml: against the paper")
    assert "| 2 h | dagger5 (rounds 4.50 h) | training | SR | 1.3 ± 1.2 | 34.0 ± 9.2 | 4.0 ± 2.0 (n=3) |" in md
    assert md.count("\n| ") == len(side) + 1 + len(claims) + 1  # two tables and their headers
    assert "**does not hold**" in md and "**holds**" in md


def test_no_rows_no_claims():
    empty = pd.DataFrame(columns=list(COLUMNS))
    assert claims_frame(empty, {}).empty and beside_paper(empty).empty
    md = claims_markdown(empty, claims_frame(empty, {}), "s")
    assert "No cell has finished" in md and "No claim can be tested yet" in md
    # one method alone: nothing to compare, but CIL++'s own hours
    one = frame_of(rows_of(PAPER, "cilpp", 2, "r", {0: 1.0}), rows_of(PAPER, "cilpp", 4, "r", {0: 3.0}))
    assert claims_frame(one, {"r": False})["kind"].tolist() == ["more-hours", "more-hours"]


def test_the_figure_draws_the_paper_on_its_conditions_panel():
    from io import BytesIO

    from PIL import Image

    from sumodrive.harness.study.figures import metrics_figure

    def pixels(frame):
        png = metrics_figure(frame, [frame["suite"].iloc[0]], ["cilpp", "att-loss"])
        with Image.open(BytesIO(png)) as img:
            return np.asarray(img.convert("RGB")).astype(int)

    rows = [rows_of(PAPER, "cilpp", h, "r", {0: 10.0}) + rows_of(PAPER, "att-loss", h, "r", {0: 50.0}) for h in (2, 4)]
    paper = frame_of(*rows)
    elsewhere = paper.assign(suite_name="nocrash-town02-busy")  # the same rows, not at the paper's condition
    a, b = pixels(paper), pixels(elsewhere)
    assert a.shape == b.shape
    grey = lambda p: ((np.ptp(p, axis=2) < 8) & (p.mean(axis=2) > 40) & (p.mean(axis=2) < 170)).sum()  # noqa: E731
    assert grey(a) > grey(b) + 500  # the paper's two grey lines, their markers and bars

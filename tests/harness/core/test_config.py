"""Weathers and suites load, and malformed files are refused with a message naming the problem."""

import pytest
import yaml

from sumodrive.harness.core.config import (
    NEW_WEATHERS,
    TRAINING_WEATHERS,
    VALIDATION_WEATHERS,
    check_learning_weathers,
    load_suite,
    load_weathers,
)
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.maps.weathergen import CARLA_PRESETS, derive, validation_presets
from sumodrive.sumo_scenarios import WEATHERS_FILE


def test_weathers_split_into_training_validation_and_test():
    w = load_weathers()
    assert set(w) == set(TRAINING_WEATHERS) | set(NEW_WEATHERS) | set(VALIDATION_WEATHERS)
    assert len(w) == 14 and set(w) == set(CARLA_PRESETS)
    assert {n for n, x in w.items() if x.split == "new"} == set(NEW_WEATHERS)
    assert {n for n, x in w.items() if x.split == "training"} == set(TRAINING_WEATHERS)
    assert {n for n, x in w.items() if x.split == "validation"} == set(VALIDATION_WEATHERS)
    assert w["HardRainNoon"].rain_intensity > w["SoftRainSunset"].rain_intensity > w["ClearNoon"].rain_intensity
    assert w["ClearSunset"].sun_elevation_deg < 15 < w["ClearNoon"].sun_elevation_deg


def test_validation_weathers_are_the_mapping_of_carla_presets():
    raw = yaml.safe_load(WEATHERS_FILE.read_text())
    assert {n: raw[n] for n in VALIDATION_WEATHERS} == validation_presets(raw)
    # the mapping gives back the clear anchors exactly, and hard rain in all but the sun's position
    for name in ("ClearNoon", "ClearSunset"):
        assert derive(name, raw) == {k: v for k, v in raw[name].items() if k != "split"}
    hard = derive("HardRainNoon", raw)
    sun_position = ("sun_elevation_deg", "sun_azimuth_deg")
    assert {k: v for k, v in hard.items() if k not in sun_position} == {
        k: v for k, v in raw["HardRainNoon"].items() if k != "split" and k not in sun_position
    }
    w = load_weathers()
    # CARLA's knobs order them: more rain, more wetness, lower sun at sunset
    assert w["HardRainSunset"].rain_intensity > w["MidRainSunset"].rain_intensity > w["SoftRainNoon"].rain_intensity > 0
    assert w["WetCloudySunset"].wetness > w["CloudySunset"].wetness == 0
    assert w["CloudySunset"].sun_elevation_deg < 15 < w["CloudyNoon"].sun_elevation_deg
    assert w["CloudyNoon"].cloudiness > w["ClearNoon"].cloudiness


def test_learning_weathers_refuse_validation_and_test_weathers():
    check_learning_weathers(TRAINING_WEATHERS, "train")
    for bad, kind in (("WetSunset", "a test weather"), ("MidRainSunset", "a validation weather")):
        with pytest.raises(SumodriveError, match=f"{bad} \\({kind}\\).*--allow-test-weather"):
            check_learning_weathers(("ClearNoon", bad), "collect")
        check_learning_weathers(("ClearNoon", bad), "collect", allow_test_weather=True)


def _suite(tmp_path, text):
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    return p


GOOD = """
protocol: nocrash
town: town02
density: busy
weathers: [WetSunset]
routes:
  - start: {lane: j00_j10_1, pos_m: 10}
    goal: {lane: j10_j20_1, pos_m: 20}
"""


_R, _SC = "pos_m: 20}", "\n    scenarios: "


def test_a_good_suite_file_loads(tmp_path):
    s = load_suite(_suite(tmp_path, GOOD))
    assert s.seeds == (0, 1, 2) and s.timeout == "nocrash" and s.routes[0].goal_pos_m == 20.0


@pytest.mark.parametrize(
    "change, words",
    [
        (("town: town02", "town: town99"), ["bad.yaml", "'town'", "town99"]),
        (("density: busy", "density: jammed"), ["'density'", "jammed"]),
        (("[WetSunset]", "[Fog]"), ["'weathers[0]'", "Fog", "valid weathers: ClearNoon"]),
        (("pos_m: 20", "pos_m: -3"), ["routes[0].goal", "pos_m"]),
        (("protocol: nocrash", "protocol: carla"), ["'protocol'", "carla"]),
        (("density: busy", "density: busy\ncolour: red"), ["unknown field", "colour"]),
        (("weathers: [WetSunset]", "weathers: [WetSunset"), ["not valid YAML"]),
        ((_R, _R + _SC + "[{type: meteor, trigger_m: 5}]"), ["routes[0].scenarios", "meteor"]),
        ((_R, _R + _SC + "[{type: control_loss, trigger_m: -5}]"), ["trigger_m", "-5"]),
        ((_R, _R + _SC + "[{type: junction_crossing, trigger_m: 5, side: up}]"), ["side", "up"]),
        ((_R, _R + _SC + "[{type: control_loss}]"), ["'routes[0].scenarios[0]'", "missing field 'trigger_m'"]),
        ((_R, _R + _SC + "[{type: control_loss, trigger_m: 50}, {type: control_loss, trigger_m: 5}]"), ["order"]),
        ((_R, _R + "\n    colour: red"), ["routes[0]", "colour"]),
        (("density: busy", "density: busy\nseeds: [0, -1]"), ["'seeds[1]'", "greater than or equal to 0", "-1"]),
        (("density: busy", "density: busy\nseeds: [true]"), ["'seeds[0]'", "integer", "True"]),
        (("density: busy", "density: busy\nseeds: []"), ["'seeds'", "at least 1 item"]),
        (("density: busy", "density: busy\ntimeout: lb3"), ["'timeout'", "'lb1'", "lb3"]),
        (("density: busy", "density: busy\ndescription: [a]"), ["'description'", "string", "['a']"]),
        (("pos_m: 20", "pos_m: '20'"), ["'routes[0].goal.pos_m'", "number", "'20'"]),
        (("pos_m: 20", "pos_m: .nan"), ["'routes[0].goal.pos_m'", "finite"]),
        (("{lane: j10_j20_1, pos_m: 20}", "5"), ["'routes[0].goal'", "mapping with fields lane, pos_m", "5"]),
        (("{lane: j10_j20_1, pos_m: 20}", "{lane: j10_j20_1}"), ["'routes[0].goal'", "missing field 'pos_m'"]),
        (("weathers: [WetSunset]\n", ""), ["missing field 'weathers'", "weather names"]),
        (("routes:", "routez:"), ["unknown field(s) routez", "valid fields: protocol"]),
        (("town: town02", "town: town99\nseeds: [-1]"), ["'town'", "(and 1 more problem(s) in the file)"]),
    ],
)
def test_malformed_suite_names_file_field_and_problem(tmp_path, change, words):
    with pytest.raises(SumodriveError) as e:
        load_suite(_suite(tmp_path, GOOD.replace(*change)))
    msg = str(e.value)
    assert "\n" not in msg
    for w in words:
        assert w in msg


@pytest.mark.parametrize(
    "change, words",
    [
        (("sun_color: [255, 250, 240]", "sun_color: [255, 250]"), ["'sun_color'", "[r, g, b]", "[255, 250]"]),
        (("sun_color: [255, 250, 240]", "sun_color: [256, 250, 240]"), ["'sun_color[0]'", "255", "256"]),
        (("ambient: 0.42", "ambient: bright"), ["'ambient'", "number", "'bright'"]),
        (("ambient: 0.42", "ambiance: 0.42"), ["unknown field(s) ambiance", "valid fields: split"]),
        (("  split: training\n", ""), ["missing field 'split'", "'training', 'validation' or 'new'"]),
    ],
)
def test_malformed_weather_file_names_file_preset_field_and_problem(tmp_path, change, words):
    text = WEATHERS_FILE.read_text()
    assert change[0] in text
    path = tmp_path / "weathers.yaml"
    path.write_text(text.replace(*change, 1))
    with pytest.raises(SumodriveError) as e:
        load_weathers(path)
    msg = str(e.value)
    assert "\n" not in msg and msg.startswith(f"{path}: weather 'ClearNoon': ")
    for w in words:
        assert w in msg


def test_route_scenarios_load(tmp_path):
    text = GOOD.replace(
        "pos_m: 20}",
        "pos_m: 20}\n    scenarios: [{type: control_loss, trigger_m: 5},"
        " {type: red_light_runner, trigger_m: 30.5, side: left}]",
    )
    s = load_suite(_suite(tmp_path, text))
    assert [(x.type, x.trigger_m, x.side) for x in s.routes[0].scenarios] == [
        ("control_loss", 5.0, None),
        ("red_light_runner", 30.5, "left"),
    ]


def test_unknown_suite_lists_valid_names():
    with pytest.raises(SumodriveError, match="valid suites: .*quickstart"):
        load_suite("no-such-suite")


def test_a_killed_writers_lock_and_temporaries_are_no_content(tmp_path):
    """``kill -9`` can leave a writer's lock and an atomic write's temporary file: the folder still
    counts as what it was (a dataset killed in its first episode), or as empty."""
    from sumodrive.harness.core.folders import DATASET, RUN, check_out, folder_kind
    from sumodrive.harness.core.lock import LOCK_NAME

    data = tmp_path / "data"
    (data / "episodes" / "town01_ClearNoon_busy_s0_e0").mkdir(parents=True)
    (data / ".manifest.json.x1y2.tmp").write_text("{")
    (data / LOCK_NAME).write_text("123\n")
    assert folder_kind(data) == DATASET
    check_out(data, DATASET)
    lone = tmp_path / "lone"
    lone.mkdir()
    (lone / LOCK_NAME).write_text("123\n")
    assert folder_kind(lone) is None
    check_out(lone, RUN)  # empty but for the lock: any kind may write there
    (lone / "notes.txt").write_text("mine")
    with pytest.raises(SumodriveError, match="not empty \\(notes.txt\\)"):
        check_out(lone, RUN)

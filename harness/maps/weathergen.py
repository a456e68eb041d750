"""CARLA's other weather presets, mapped onto the renderer's weather fields: the validation weathers.

CARLA describes a preset by a few physical knobs (0-100 cloudiness, precipitation and
precipitation deposits, the sun's altitude, a fog density); the renderer by what they look like
(sun and sky colours, ambient light, a fog extinction per metre, rain and wetness 0-1,
``sumo_scenarios/weathers.yaml``). Our six presets were set by eye. The eight others are derived
here from CARLA's knobs (the facts in :data:`CARLA_PRESETS`, CARLA 0.9.15's
``WeatherParameters.cpp``) by interpolating between *training* weathers only, so that no test
weather shapes a validation weather:

* the time of day picks the clear anchor: ``ClearNoon`` (CARLA altitude 45) or ``ClearSunset``
  (altitude 15); its sun position stays;
* ``o = (cloudiness - 5) / 95`` (0 for CARLA's clear presets, 1 for its hard rain) moves
  cloudiness, sun colour, sun intensity, ambient light, sky and fog colours from the clear anchor
  towards ``HardRainNoon`` (colours and intensities scaled by the clear anchor's brightness
  relative to ``ClearNoon``, so an overcast sunset stays darker than an overcast noon);
* the fog density moves linearly from the clear anchor's (CARLA fog density 2) to
  ``HardRainNoon``'s (CARLA 7);
* ``rain_intensity = precipitation / 100 x 0.9`` (``HardRainNoon``'s 0.9 at 100);
* ``wetness = min(1, deposits / 50 x 0.85)`` (``WetNoon``'s 0.85 at CARLA's 50).

The mapping gives back ``ClearNoon`` and ``ClearSunset`` exactly and ``HardRainNoon`` in every
field but the sun's position (a test holds it to that), and :func:`validation_presets` is what
``weathers.yaml`` holds for the eight (another test compares them field by field).
"""

from __future__ import annotations

#: CARLA 0.9.15's presets: (cloudiness, precipitation, precipitation_deposits, sun_altitude_deg,
#: fog_density), each 0-100 but the altitude. The first four and ``SoftRainSunset``/``WetSunset``
#: are our training and test weathers (their renderer values were set by eye before this mapping).
CARLA_PRESETS: dict[str, tuple[float, float, float, float, float]] = {
    "ClearNoon": (5.0, 0.0, 0.0, 45.0, 2.0),
    "CloudyNoon": (60.0, 0.0, 0.0, 45.0, 3.0),
    "WetNoon": (5.0, 0.0, 50.0, 45.0, 3.0),
    "WetCloudyNoon": (60.0, 0.0, 50.0, 45.0, 3.0),
    "MidRainyNoon": (60.0, 60.0, 60.0, 45.0, 3.0),
    "HardRainNoon": (100.0, 100.0, 90.0, 45.0, 7.0),
    "SoftRainNoon": (20.0, 30.0, 50.0, 45.0, 3.0),
    "ClearSunset": (5.0, 0.0, 0.0, 15.0, 2.0),
    "CloudySunset": (60.0, 0.0, 0.0, 15.0, 3.0),
    "WetSunset": (5.0, 0.0, 50.0, 15.0, 2.0),
    "WetCloudySunset": (60.0, 0.0, 50.0, 15.0, 2.0),
    "MidRainSunset": (60.0, 60.0, 60.0, 15.0, 3.0),
    "HardRainSunset": (100.0, 100.0, 90.0, 15.0, 7.0),
    "SoftRainSunset": (20.0, 30.0, 50.0, 15.0, 2.0),
}

#: The validation weathers: CARLA's presets that are neither a training nor a test weather.
VALIDATION_NAMES = ("CloudyNoon", "WetCloudyNoon", "MidRainyNoon", "SoftRainNoon",
                    "CloudySunset", "WetCloudySunset", "MidRainSunset", "HardRainSunset")  # fmt: skip

_RAIN_AT_100 = 0.9  # HardRainNoon's rain_intensity
_WET_AT_50 = 0.85  # WetNoon's wetness
_COLOURS = ("sun_color", "sky_zenith", "sky_horizon", "fog_color")


def _brightness(preset: dict) -> float:
    return sum(preset["sky_zenith"]) + sum(preset["sky_horizon"])


def derive(name: str, anchors: dict[str, dict]) -> dict:
    """The renderer fields (as in ``weathers.yaml``, without ``split``) of CARLA preset ``name``,
    from the training weathers' entries ``anchors`` (name -> fields; ClearNoon, ClearSunset,
    HardRainNoon are used)."""
    cloud, precip, deposits, altitude, fog = CARLA_PRESETS[name]
    clear = anchors["ClearNoon" if altitude >= 30.0 else "ClearSunset"]
    noon, rain = anchors["ClearNoon"], anchors["HardRainNoon"]
    o = min(max((cloud - 5.0) / 95.0, 0.0), 1.0)
    scale = _brightness(clear) / _brightness(noon)  # overcast at sunset is darker than at noon

    def lerp(a: float, b: float, t: float) -> float:
        return a + (b - a) * t

    out: dict = {
        "sun_elevation_deg": float(clear["sun_elevation_deg"]),
        "sun_azimuth_deg": float(clear["sun_azimuth_deg"]),
    }
    for key in _COLOURS:
        target = [min(255.0, c * scale) for c in rain[key]] if key != "sun_color" else list(rain[key])
        out[key] = [int(round(lerp(a, b, o))) for a, b in zip(clear[key], target, strict=True)]
    out["sun_intensity"] = round(lerp(clear["sun_intensity"],
                                      clear["sun_intensity"] * rain["sun_intensity"] / noon["sun_intensity"], o), 4)
    out["ambient"] = round(lerp(clear["ambient"], clear["ambient"] * rain["ambient"] / noon["ambient"], o), 4)
    out["cloudiness"] = round(lerp(clear["cloudiness"], rain["cloudiness"], o), 4)
    out["fog_density"] = round(lerp(clear["fog_density"], rain["fog_density"], min(max((fog - 2.0) / 5.0, 0.0), 1.0)),
                               6)  # fmt: skip
    out["rain_intensity"] = round(precip / 100.0 * _RAIN_AT_100, 4)
    out["wetness"] = round(min(1.0, deposits / 50.0 * _WET_AT_50), 4)
    return out


def validation_presets(anchors: dict[str, dict]) -> dict[str, dict]:
    """Every validation weather's fields, ``split: validation`` first, in :data:`VALIDATION_NAMES` order."""
    return {n: {"split": "validation", **derive(n, anchors)} for n in VALIDATION_NAMES}

"""``SensorInterface``: the step's sensor data, keyed by sensor id, as ``(frame, data)``."""

from __future__ import annotations


class SensorConfigurationInvalid(Exception):
    """A sensor list the run cannot provide (a duplicated id, an unknown sensor)."""


class SensorReceivedNoData(Exception):
    """A sensor gave no data for the frame asked for."""


class SensorInterface:
    """The registered sensors (``_sensors_objects``: id -> its spec dict) and their latest data."""

    def __init__(self) -> None:
        self._sensors_objects: dict = {}
        self._data: dict = {}
        self._opendrive_tag = None

    def register_sensor(self, tag, sensor_type, sensor) -> None:
        if tag in self._sensors_objects:
            raise SensorConfigurationInvalid(f"Duplicated sensor tag [{tag}]")
        self._sensors_objects[tag] = sensor

    def update_sensor(self, tag, data, frame) -> None:
        if tag not in self._sensors_objects:
            raise SensorConfigurationInvalid(f"The sensor with tag [{tag}] has not been created")
        self._data[tag] = (frame, data)

    def get_data(self, frame=None) -> dict:
        """Every registered sensor's ``(frame, data)`` of ``frame`` (the latest when None)."""
        missing = [t for t in self._sensors_objects if t not in self._data or
                   (frame is not None and self._data[t][0] != frame)]  # fmt: skip
        if missing:
            raise SensorReceivedNoData(f"no data of frame {frame} from sensor(s) {', '.join(map(str, missing))}")
        return {t: self._data[t] for t in self._sensors_objects}

"""CARLA's navigation helpers: here only ``RoadOption`` (``local_planner``)."""

"""Scenario data shipped with sumodrive: towns, weathers and benchmark suites."""

from pathlib import Path

ROOT = Path(__file__).resolve().parent
TOWNS_DIR = ROOT / "towns"
SUITES_DIR = ROOT / "suites"
WEATHERS_FILE = ROOT / "weathers.yaml"

"""The package layout (the rest of the metadata is in pyproject.toml): the project's folders stay at
the top of the repository and install under the one import name ``sumodrive``, so that the wheel
puts nothing but ``sumodrive`` on the import path (an agent's own ``model.py`` or ``utils.py`` stays
its own). ``harness/`` becomes ``sumodrive.harness``, and so on for every sub-package."""

from setuptools import find_packages, setup

FOLDERS = ("harness", "model", "render", "sumo_scenarios")

package_dir = {"sumodrive": "sumodrive"}
packages = ["sumodrive"]
for folder in FOLDERS:
    package_dir[f"sumodrive.{folder}"] = folder
    packages += [f"sumodrive.{folder}", *(f"sumodrive.{folder}.{sub}" for sub in find_packages(folder))]

setup(packages=packages, package_dir=package_dir)

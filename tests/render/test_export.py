"""``sumodrive render --export-scene``: the glTF holds exactly the triangles the renderer draws,
each in its label's colour, and loads back with trimesh."""

from __future__ import annotations

import io

import numpy as np
import pytest
import trimesh

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.maps.mapinfo import load_map
from sumodrive.harness.runs.render_tool import render_to_folder
from sumodrive.render.actors import build_actors
from sumodrive.render.export import Z_UP_TO_Y_UP, scene_glb
from sumodrive.render.labels import CARLA_PALETTE
from sumodrive.render.renderer import renderer_for


def _load(data: bytes) -> trimesh.Scene:
    return trimesh.load(io.BytesIO(data), file_type="glb")


def test_exported_scene_has_the_renderers_triangles_and_label_colours(snapshot):
    static = renderer_for("town02").scene
    actors = build_actors(snapshot(vehicles=[("c", "car", 10.0, 5.0, 0.3, (4.6, 1.85, 1.5), (200, 30, 30))],
                                   pedestrians=[("p", 3.0, 4.0, 1.0)]))  # fmt: skip
    assert actors.n_faces > 0
    scene = _load(scene_glb(static, actors))
    assert set(scene.geometry) == {"static", "actors"}
    for name, n_faces, labels in (("static", static.n_faces, static.label), ("actors", actors.n_faces, actors.label)):
        mesh = scene.geometry[name]
        assert len(mesh.faces) == n_faces
        assert np.array_equal(mesh.visual.face_colors[:, :3], CARLA_PALETTE[labels])
        assert np.allclose(scene.graph[name][0], Z_UP_TO_Y_UP)
    # the vertices are the world's: the static mesh spans the town's bounds
    lo, hi = scene.geometry["static"].bounds
    assert np.allclose(lo, static.vertices.min(axis=0)) and np.allclose(hi, static.vertices.max(axis=0))


def test_render_cli_exports_the_frame(tmp_path):
    out = tmp_path / "scene" / "town02.glb"
    paths = render_to_folder("town02", "ClearNoon", seed=1, density="regular", warmup_steps=30,
                             out_dir=tmp_path / "frame", export_scene=out)  # fmt: skip
    assert out in paths and out.is_file()
    scene = _load(out.read_bytes())
    n_static = renderer_for("town02").scene.n_faces
    assert len(scene.geometry["static"].faces) == n_static
    assert "actors" in scene.geometry and len(scene.geometry["actors"].faces) > 0
    colours = {tuple(c) for c in scene.geometry["static"].visual.face_colors[:, :3].tolist()}
    assert colours <= {tuple(c) for c in CARLA_PALETTE.tolist()} and len(colours) >= 5
    assert load_map("town02").town == "town02"


def test_export_needs_a_glb_name(tmp_path):
    with pytest.raises(SumodriveError, match=r"\.glb"):
        render_to_folder("town02", "ClearNoon", 0, "empty", 0, tmp_path, export_scene=tmp_path / "x.obj")

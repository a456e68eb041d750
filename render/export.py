"""The scene as glTF: the town's static triangles and a frame's actors, for a look in any 3-D viewer.

``scene_glb`` builds a ``trimesh.Scene`` of two meshes, ``static`` and ``actors``, exactly the
triangles the renderer draws, each face coloured by its CARLA label colour (``labels.CARLA_PALETTE``:
the colours of the ``seg_*_color.png`` images) and carrying its label id in the mesh metadata, and
exports it as binary glTF. glTF is y-up: the scene's root node turns the world frame (x east, y
north, z up) to x east, y up, z south; the vertices themselves stay in world metres.
"""

from __future__ import annotations

import numpy as np
import trimesh

from sumodrive.render.actors import ActorMesh
from sumodrive.render.labels import CARLA_PALETTE
from sumodrive.render.scene import StaticScene

#: world (z up) -> glTF (y up): x stays, y = z, z = -y
Z_UP_TO_Y_UP = np.array([[1.0, 0, 0, 0], [0, 0, 1.0, 0], [0, -1.0, 0, 0], [0, 0, 0, 1.0]])


def labelled_mesh(vertices: np.ndarray, faces: np.ndarray, labels: np.ndarray) -> trimesh.Trimesh:
    """A mesh of (F, 3) ``faces`` over ``vertices`` with every face in its label's colour; vertices
    are not shared between faces, so each face keeps its own colour in a vertex-coloured format."""
    faces = np.asarray(faces, np.int64).reshape(-1, 3)
    labels = np.asarray(labels, np.uint8)
    corners = np.asarray(vertices, np.float64)[faces.ravel()]
    rgba = np.concatenate([CARLA_PALETTE[labels], np.full((len(labels), 1), 255, np.uint8)], axis=1)
    mesh = trimesh.Trimesh(corners, np.arange(len(corners)).reshape(-1, 3), process=False,
                           vertex_colors=np.repeat(rgba, 3, axis=0))  # fmt: skip
    mesh.metadata["labels"] = labels.tolist()
    return mesh


def scene_of(static: StaticScene, actors: ActorMesh | None = None) -> trimesh.Scene:
    """The ``trimesh.Scene`` of the static town and (optionally) a frame's actors."""
    scene = trimesh.Scene(base_frame="world")
    scene.add_geometry(labelled_mesh(static.vertices, static.global_faces(), static.label), node_name="static",
                       geom_name="static", transform=Z_UP_TO_Y_UP)  # fmt: skip
    if actors is not None and actors.n_faces:
        scene.add_geometry(labelled_mesh(actors.vertices, actors.faces, actors.label), node_name="actors",
                           geom_name="actors", transform=Z_UP_TO_Y_UP)  # fmt: skip
    return scene


def scene_glb(static: StaticScene, actors: ActorMesh | None = None) -> bytes:
    """Binary glTF (``.glb``) of :func:`scene_of`."""
    return scene_of(static, actors).export(file_type="glb")

"""Static scene and actor meshes: geometry helpers with hand-computed answers, chunking, town content."""

from __future__ import annotations

import numpy as np
import pytest

from harness.maps.mapinfo import load_map
from render import labels as L
from render import scene as S
from render.actors import LAMP_OFF_RGB, LAMP_ON_RGB, build_actors, lamp_colors, lamp_states

# ----------------------------------------------------------------------------------- helpers


def test_strip_of_a_straight_line_is_a_rectangle():
    v, f = S.strip(np.array([[0.0, 0.0], [10.0, 0.0]]), 2.0, 0.15)
    assert v.shape == (4, 3) and f.shape == (2, 3)
    np.testing.assert_allclose(v, [[0, 1, 0.15], [0, -1, 0.15], [10, 1, 0.15], [10, -1, 0.15]], atol=1e-12)
    area = 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum()
    assert area == pytest.approx(20.0)


def test_strip_keeps_its_width_round_a_right_angle():
    v, _ = S.strip(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]), 2.0, 0.0)
    # mitred corner: left (inner) at (9, 1), right (outer) at (11, -1)
    np.testing.assert_allclose(v[2, :2], [9.0, 1.0], atol=1e-9)
    np.testing.assert_allclose(v[3, :2], [11.0, -1.0], atol=1e-9)


def test_densify_and_dashes():
    p = S.densify(np.array([[0.0, 0.0], [20.0, 0.0]]), 8.0)
    assert len(p) == 4 and np.max(np.diff(p[:, 0])) <= 8.0
    pieces = S.dashes(np.array([[0.0, 0.0], [20.0, 0.0]]), 3.0, 3.0)
    spans = [(float(q[0, 0]), float(q[-1, 0])) for q in pieces]
    assert spans == [(0.0, 3.0), (6.0, 9.0), (12.0, 15.0), (18.0, 20.0)]


def test_polygon_and_prism():
    sq = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]])
    v, f = S.polygon(sq, 2.0)
    area = 0.5 * np.abs(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])[:, 2]).sum()
    assert area == pytest.approx(12.0) and np.all(v[:, 2] == 2.0)
    v, f, side = S.prism(sq, 0.0, 5.0, bottom=True)
    import trimesh

    mesh = trimesh.Trimesh(v, f, process=True)
    assert mesh.is_watertight
    assert abs(mesh.volume) == pytest.approx(60.0)
    assert side.sum() == 8  # 4 walls x 2 triangles


def test_icosphere_is_a_unit_sphere():
    v, f = S.icosphere(1)
    assert f.shape == (80, 3)
    np.testing.assert_allclose(np.linalg.norm(v, axis=1), 1.0)


def test_chunk_soup_keeps_every_triangle_and_bounds_chunks():
    rng = np.random.default_rng(0)
    verts = np.column_stack([rng.uniform(0, 200, (300, 2)), rng.uniform(0, 5, 300)])
    faces = rng.integers(0, 300, (200, 3))
    order, v2, local, vstart, fstart, aabb = S.chunk_soup(verts, faces, chunk_m=50.0)
    chunk_of_face = np.repeat(np.arange(len(aabb)), np.diff(fstart))
    glob = local.astype(np.int64) + vstart[chunk_of_face][:, None]
    np.testing.assert_array_equal(v2[glob], verts[faces[order]])
    for c in range(len(aabb)):
        pv = v2[vstart[c] : vstart[c + 1]]
        assert np.all(pv >= aabb[c, 0]) and np.all(pv <= aabb[c, 1])
        assert np.all(local[fstart[c] : fstart[c + 1]] < vstart[c + 1] - vstart[c])
    # faces of one chunk have their centroids in one 50 m cell
    cen = verts[faces[order]].mean(axis=1)
    for c in range(len(aabb)):
        cells = np.floor(cen[fstart[c] : fstart[c + 1], :2] / 50.0)
        assert len(np.unique(cells, axis=0)) == 1


# ----------------------------------------------------------------------------------- a town


@pytest.fixture(scope="module")
def town02():
    return S.build_scene(load_map("town02"))


def test_town_scene_content(town02):
    sc = town02
    present = set(np.unique(sc.label).tolist())
    want = {L.ROAD, L.ROAD_LINE, L.SIDEWALK, L.BUILDING, L.VEGETATION, L.POLE, L.TRAFFIC_LIGHT, L.TRAFFIC_SIGN,
            L.TERRAIN}  # fmt: skip
    assert want <= present
    np.testing.assert_allclose(np.linalg.norm(sc.normal, axis=1), 1.0, atol=1e-5)
    assert sc.material.max() < S.N_MATERIALS
    g = sc.global_faces()
    zs = sc.vertices[g][:, :, 2]
    flat = np.ptp(zs, axis=1) == 0.0
    # road at 0, paint 2 cm above it, terrain 2 cm below, sidewalk tops raised to 0.15 m
    assert np.all(zs[flat & (sc.label == L.ROAD)] == 0.0)
    assert np.all(zs[flat & (sc.label == L.ROAD_LINE)] == pytest.approx(0.02))
    assert np.all(zs[sc.label == L.TERRAIN] == pytest.approx(-0.02))
    assert np.all(zs[flat & (sc.label == L.SIDEWALK)] == pytest.approx(0.15))
    # curbs: vertical sidewalk faces from the road up to the sidewalk
    assert np.any(~flat & (sc.label == L.SIDEWALK))
    # one lamp triple per head; lamps only on traffic-light faces
    assert len(sc.lamp_tls) % 3 == 0 and len(sc.lamp_tls) > 0
    assert np.all(sc.label[sc.lamp >= 0] == L.TRAFFIC_LIGHT)
    assert set(np.unique(sc.lamp[sc.lamp >= 0])) == set(range(len(sc.lamp_tls)))
    # buildings reach their heights
    m = load_map("town02")
    assert zs[sc.label == L.BUILDING].max() == pytest.approx(max(b[1] for b in m.scenery.buildings))


def test_scene_is_deterministic_and_town05_fits_the_budget(town02):
    again = S.build_scene(load_map("town02"))
    np.testing.assert_array_equal(again.vertices, town02.vertices)
    np.testing.assert_array_equal(again.color, town02.color)
    big = S.build_scene(load_map("town05"))
    assert big.n_faces < 150_000
    assert big.n_chunks > 20


def test_disk_cache_round_trip(monkeypatch, tmp_path):
    monkeypatch.setenv("SUMODRIVE_CACHE", str(tmp_path))
    S.load_scene.cache_clear()
    try:
        built = S.load_scene("town02")
        assert len(list(tmp_path.glob("scene-town02-*.npz"))) == 1
        S.load_scene.cache_clear()
        loaded = S.load_scene("town02")
        assert loaded is not built
        for k in ("vertices", "faces", "label", "color", "normal", "lamp", "lamp_lane", "chunk_aabb"):
            np.testing.assert_array_equal(getattr(loaded, k), getattr(built, k))
    finally:
        S.load_scene.cache_clear()


# ----------------------------------------------------------------------------------- actors


def test_actor_mesh_has_true_size_pose_and_colour(snapshot):
    snap = snapshot(vehicles=[("v0", "car", 10.0, 5.0, np.pi / 2, (4.6, 1.85, 1.5), (200, 10, 20)),
                              ("v1", "bus", -20.0, 0.0, 0.0, (11.0, 2.5, 3.1), (10, 200, 20))],
                    pedestrians=[("p0", 3.0, 4.0, 0.0)])  # fmt: skip
    a = build_actors(snap)
    # the car turned by 90 deg: 1.85 m along x, 4.6 m along y, 1.5 m high
    car = a.aabb[[i for i in range(3) if np.allclose(a.aabb[i, 0, :2], [10 - 0.925, 5 - 2.3])][0]]
    np.testing.assert_allclose(car, [[10 - 0.925, 5 - 2.3, 0.0], [10 + 0.925, 5 + 2.3, 1.5]], atol=1e-9)
    assert set(np.unique(a.label).tolist()) == {L.VEHICLE, L.PEDESTRIAN}
    assert np.all(a.vertices[a.faces[a.label == L.PEDESTRIAN]][:, :, 2].max() == pytest.approx(1.75))
    # the paint colour appears on the car's faces
    car_faces = a.actor == 0
    assert np.any(np.all(a.color[car_faces] == (200, 10, 20), axis=1))
    excl = build_actors(snap, exclude_vehicle="v0")
    assert len(excl.aabb) == 2


def test_pedestrian_clothes_are_a_stable_function_of_the_id(snapshot):
    s1 = snapshot(pedestrians=[("p7", 0.0, 0.0, 0.0), ("p8", 5.0, 0.0, 0.0)])
    s2 = snapshot(pedestrians=[("p8", 5.0, 0.0, 0.0), ("p7", 0.0, 0.0, 0.0)])
    a1, a2 = build_actors(s1), build_actors(s2)
    c1 = {k: a1.color[a1.actor == i] for i, k in enumerate(["p7", "p8"])}
    c2 = {k: a2.color[a2.actor == i] for i, k in enumerate(["p8", "p7"])}
    for k in c1:
        np.testing.assert_array_equal(c1[k], c2[k])


def test_lamps_follow_the_light_state(town02, snapshot):
    sc = town02
    tls, lane = str(sc.lamp_tls[0]), str(sc.lamp_lane[0])
    heads = (sc.lamp_tls == tls) & (sc.lamp_lane == lane)
    for state, slot in (("r", 0), ("y", 1), ("G", 2), ("g", 2)):
        lit = lamp_states(sc, snapshot(lights=[(tls, lane, state)]))
        assert np.all(lit[heads] == (sc.lamp_slot[heads] == slot))
        assert not np.any(lit[~heads])
    # green wins over red when a lane has both (straight and turn links)
    lit = lamp_states(sc, snapshot(lights=[(tls, lane, "r"), (tls, lane, "G")]))
    assert np.all(lit[heads] == (sc.lamp_slot[heads] == 2))
    col = lamp_colors(sc, snapshot(lights=[(tls, lane, "r")]))
    np.testing.assert_array_equal(col[np.flatnonzero(heads & (sc.lamp_slot == 0))[0]], LAMP_ON_RGB[0])
    np.testing.assert_array_equal(col[np.flatnonzero(heads & (sc.lamp_slot == 2))[0]], LAMP_OFF_RGB[2])


def test_faces_are_wound_to_be_seen_from_outside(town02):
    """Back-face culling needs every visible face counter-clockwise from the camera: flat ground-level
    surfaces face up, solids are wound outwards (consistent winding, positive volume)."""
    import trimesh

    sc = town02
    g = sc.global_faces()
    flat = np.ptp(sc.vertices[g][:, :, 2], axis=1) == 0.0
    for lab in (L.ROAD, L.ROAD_LINE, L.SIDEWALK, L.TERRAIN):
        m = (sc.label == lab) & flat
        assert m.sum() > 50 and np.all(sc.normal[m, 2] > 0.0)
    for lab in (L.BUILDING, L.VEGETATION, L.POLE, L.TRAFFIC_LIGHT, L.TRAFFIC_SIGN):
        comps = trimesh.Trimesh(sc.vertices, g[sc.label == lab], process=True).split(only_watertight=False)
        assert all(c.is_winding_consistent for c in comps)
        closed = [c for c in comps if c.is_watertight]
        assert closed and all(c.volume > 0.0 for c in closed)
    from render.actors import template

    for kind in ("car", "van", "truck", "bus", "motorcycle", "bicycle", "pedestrian"):
        t = template(kind)
        comps = trimesh.Trimesh(t.vertices, t.faces, process=True).split(only_watertight=False)
        assert all(c.is_winding_consistent for c in comps)
        assert all(c.volume > 0.0 for c in comps if c.is_watertight)


def test_curbs_and_lamps_face_outwards():
    v, f = S.strip(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 0.2], [0.0, 0.3]]), 2.0, 0.0)
    assert np.all(S.face_normals(v, f)[:, 2] > 0.0)  # even where the strip folds over
    v, f, _ = S.prism(np.array([[0.0, 0.0], [0.0, 3.0], [4.0, 3.0], [4.0, 0.0]]), 0.0, 2.0, bottom=True)  # CW
    n = S.face_normals(v, f)
    out = v[f].mean(axis=1) - (2.0, 1.5, 1.0)
    assert np.all(np.einsum("ij,ij->i", n, out) > 0.0)
    mb = S.MeshBuilder()
    S._light_head(mb, (0.0, 0.0, 0.0), 0.0, 0)  # traffic arriving along +x: the lamps face -x
    verts, faces, _, _, mat, _ = mb.arrays()
    lamp_n = S.face_normals(verts, faces[mat == S.MAT_LAMP])
    np.testing.assert_allclose(lamp_n, np.tile([-1.0, 0.0, 0.0], (len(lamp_n), 1)), atol=1e-9)


def test_build_actors_kernel_matches_numpy_reference(snapshot):
    from render.actors import build_actors_reference

    rng = np.random.default_rng(4)
    kinds = ["car", "van", "truck", "bus", "motorcycle", "bicycle", "tram", "car"]
    vehicles = [(f"v{i}", k, *rng.uniform(-50, 50, 2), rng.uniform(-3.2, 3.2), tuple(rng.uniform(1, 8, 3)),
                 tuple(rng.integers(0, 255, 3))) for i, k in enumerate(kinds * 3)]  # fmt: skip
    peds = [(f"p{i}", *rng.uniform(-50, 50, 2), rng.uniform(-3.2, 3.2)) for i in range(7)]
    snap = snapshot(vehicles=vehicles, pedestrians=peds)
    for exclude in (None, "v3"):
        a, b = build_actors(snap, exclude_vehicle=exclude), build_actors_reference(snap, exclude_vehicle=exclude)
        for k in ("vertices", "faces", "label", "color", "material", "normal", "actor", "aabb", "face_start"):
            x, y = getattr(a, k), getattr(b, k)
            assert x.dtype == y.dtype and x.shape == y.shape, k
            np.testing.assert_allclose(x.astype(float), y.astype(float), rtol=1e-12, atol=1e-12, err_msg=k)
        assert np.array_equal(a.faces32, a.faces)
        assert np.all(np.diff(a.face_start) > 0) and a.face_start[-1] == a.n_faces
    assert build_actors(snapshot()).n_faces == 0

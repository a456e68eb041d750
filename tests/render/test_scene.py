"""Static scene and actor meshes: geometry helpers with hand-computed answers, chunking, town content."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from sumodrive.harness.maps.mapinfo import load_map
from sumodrive.render import labels as L
from sumodrive.render import scene as S
from sumodrive.render.actors import LAMP_OFF_RGB, LAMP_ON_RGB, build_actors, lamp_colors, lamp_states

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


def test_flat_polygon_is_triangulated_by_trimesh_and_faces_up():
    sq = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]])
    for poly in (sq, sq[::-1]):  # counter-clockwise and clockwise input
        mesh = S.flat_polygon(poly, 2.0)
        assert isinstance(mesh, trimesh.Trimesh) and len(mesh.faces) == 2
        assert mesh.area == pytest.approx(12.0) and np.all(mesh.vertices[:, 2] == 2.0)
        np.testing.assert_allclose(mesh.face_normals, [[0.0, 0.0, 1.0]] * 2, atol=1e-12)
    ell = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [1.0, 1.0], [1.0, 3.0], [0.0, 3.0]])  # concave
    mesh = S.flat_polygon(ell[::-1], 0.0)
    assert mesh.area == pytest.approx(6.0) and np.all(mesh.face_normals[:, 2] > 0.99)
    assert len(S.flat_polygon(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]]), 0.0).faces) == 0


def test_extrusion_is_trimesh_and_wound_outwards():
    sq = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]])
    for poly in (sq, sq[::-1]):
        closed = S.extrusion(poly, 0.0, 5.0, bottom=True)
        merged = trimesh.Trimesh(closed.vertices, closed.faces, process=True)
        assert merged.is_watertight and merged.is_winding_consistent
        assert merged.volume == pytest.approx(60.0)  # positive: outwards
        # standing on the ground: no bottom cap, the walls and the roof reach their heights
        open_ = S.extrusion(poly, -0.02, 5.0)
        z = open_.vertices[open_.faces][:, :, 2]
        walls = np.ptp(z, axis=1) > 0.0
        assert walls.sum() == 8 and (~walls).sum() == 2  # 4 walls x 2 triangles, a roof of 2
        assert np.all(z[~walls] == 5.0) and z.min() == -0.02
        assert open_.area_faces[~walls].sum() == pytest.approx(12.0)
        assert open_.area_faces[walls].sum() == pytest.approx(14.0 * 5.02)
        assert trimesh.Trimesh(open_.vertices, open_.faces, process=True).is_winding_consistent


def test_trimesh_primitives_are_wound_outwards():
    box = S.unit_box()
    assert box.is_watertight and box.volume == pytest.approx(1.0)
    np.testing.assert_allclose(box.bounds, [[-0.5, -0.5, 0.0], [0.5, 0.5, 1.0]])
    for n in (6, 8):
        cyl = trimesh.Trimesh(S.unit_cylinder(n, bottom=True).vertices, S.unit_cylinder(n, bottom=True).faces)
        assert cyl.is_watertight and cyl.is_winding_consistent
        assert cyl.volume == pytest.approx(0.5 * n * np.sin(2.0 * np.pi / n))  # the n-gon's area x 1
        post = S.unit_cylinder(n)
        assert np.all(post.face_normals[:, 2] > -0.5)  # no bottom cap
        assert trimesh.Trimesh(post.vertices, post.faces).is_winding_consistent
        rim = post.vertices[np.hypot(post.vertices[:, 0], post.vertices[:, 1]) > 0.5]
        angles = np.sort(np.unique(np.round(np.degrees(np.arctan2(rim[:, 1], rim[:, 0])) % 360.0, 6)))
        np.testing.assert_allclose(angles, (np.arange(n) + 0.5) * 360.0 / n)  # a flat side faces +x
        np.testing.assert_allclose(np.hypot(rim[:, 0], rim[:, 1]), 1.0)
        assert post.vertices[:, 2].min() == 0.0 and post.vertices[:, 2].max() == 1.0
    # placements (scale, turn, move) keep the winding: the placed box still has a positive volume
    mb = S.MeshBuilder()
    mb.add(box, 0, (0, 0, 0), 0, transform=S.box_placement((3.0, 4.0, 1.0), (2.0, 0.5, 0.25), 0.7))
    v, f = mb.arrays()[:2]
    placed = trimesh.Trimesh(v, f)
    assert placed.volume == pytest.approx(0.25) and placed.is_winding_consistent
    np.testing.assert_allclose(placed.vertices[:, 2].min(), 1.0)


def test_tree_crown_is_trimeshs_unit_icosphere():
    crown = S.tree_crown()
    assert crown.faces.shape == (80, 3) and crown.vertices.shape == (42, 3)
    np.testing.assert_allclose(np.linalg.norm(crown.vertices, axis=1), 1.0)
    assert crown.is_watertight and crown.is_winding_consistent and crown.volume > 0.0
    # numbered the classic way: the icosahedron, then its edge midpoints, edges in face order
    ico = trimesh.creation.icosahedron()
    np.testing.assert_allclose(crown.vertices[:12], ico.vertices)
    a, b = ico.faces[0, :2]
    mid = ico.vertices[a] + ico.vertices[b]
    np.testing.assert_allclose(crown.vertices[12], mid / np.linalg.norm(mid), atol=1e-12)
    ref = trimesh.creation.icosphere(1)
    assert np.isclose(crown.volume, ref.volume) and np.isclose(crown.area, ref.area)


def test_facing_turns_a_face_up_mesh_towards_a_direction():
    sq = S.flat_polygon(np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]), 0.0)
    for d in ((1.0, 0.0), (0.0, -1.0), (-0.6, 0.8)):
        tf = S.facing((5.0, 6.0, 2.0), d, (0.1, 0.2, 1.0))
        assert np.linalg.det(tf[:3, :3]) > 0.0
        mb = S.MeshBuilder()
        mb.add(sq, 0, (0, 0, 0), 0, transform=tf)
        v, f = mb.arrays()[:2]
        np.testing.assert_allclose(S.face_normals(v, f), [[d[0], d[1], 0.0]] * 2, atol=1e-7)
        np.testing.assert_allclose(np.ptp(v[:, 2]), 0.4)  # +y went up, scaled by 0.2
        np.testing.assert_allclose(v.mean(axis=0), (5.0, 6.0, 2.0))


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


def test_buildings_and_signs_keep_their_sizes_and_places(town02):
    """The extruded buildings cover their footprints up to their heights; each stop sign's octagonal
    plate faces the traffic it stands for, 6 cm in front of its post at 2.1 m."""
    import shapely

    sc, m = town02, load_map("town02")
    g = sc.global_faces()
    tri = sc.vertices[g]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    bld = sc.label == L.BUILDING
    roof = bld & (sc.material == S.MAT_ROOF)
    fps = [shapely.Polygon(fp) for fp, _, _ in m.scenery.buildings]
    assert area[roof].sum() == pytest.approx(sum(p.area for p in fps), rel=1e-9)
    walls = sum(p.length * (h - S.TERRAIN_Z_M) for p, (_, h, _) in zip(fps, m.scenery.buildings, strict=True))
    assert area[bld & ~roof].sum() == pytest.approx(walls, rel=1e-9)
    assert np.all(np.abs(sc.normal[bld & ~roof, 2]) < 1e-6) and np.all(sc.normal[roof, 2] > 0.999)
    assert tri[bld][:, :, 2].min() == pytest.approx(S.TERRAIN_Z_M)
    plate = sc.label == L.TRAFFIC_SIGN
    octagon = 2.0 * np.sqrt(2.0) * 0.4**2
    for x, y, h in m.scenery.signs:
        fwd = np.array([np.cos(h), np.sin(h), 0.0])
        near = plate & (np.linalg.norm(tri.mean(axis=1)[:, :2] - (x, y), axis=1) < 0.5)
        front = near & (sc.normal @ -fwd > 0.999)
        assert area[front].sum() == pytest.approx(octagon)
        np.testing.assert_allclose(tri[front].reshape(-1, 3) @ -fwd, np.dot((x, y, 0.0), -fwd) + 0.06, atol=1e-9)
        np.testing.assert_allclose(tri[front].reshape(-1, 3)[:, 2].mean(), 2.1, atol=0.05)
        assert tri[front].reshape(-1, 3)[:, 2].max() == pytest.approx(2.1 + 0.4 * np.sin(3 * np.pi / 8))  # flat top


def test_scene_is_deterministic_and_town05_fits_the_budget(town02):
    again = S.build_scene(load_map("town02"))
    for k in ("vertices", "faces", "chunk_vert_start", "chunk_face_start", "chunk_aabb", "label", "color", "material",
              "normal", "lamp", "lamp_tls", "lamp_lane", "lamp_slot"):  # fmt: skip
        np.testing.assert_array_equal(getattr(again, k), getattr(town02, k), err_msg=k)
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


def test_lamp_colours_are_kept_while_the_worlds_lights_do_not_change():
    """The World hands out the same read-only light arrays while no light changes; the colours of the
    last call are reused for them, and computed again (equal to a fresh computation) once one
    changes."""
    from sumodrive.harness.sim.world import World
    from sumodrive.render.scene import load_scene

    sc = load_scene("town02")
    with World("town02", "empty", seed=0) as w:
        snap = w.step()
        first = lamp_colors(sc, snap)
        kept = changed = 0
        for _ in range(400):
            nxt = w.step()
            col = lamp_colors(sc, nxt)
            if nxt.light_state is snap.light_state:
                assert col is first
                kept += 1
            else:
                assert col is not first
                changed += 1
            slot = sc.lamp_slot.astype(np.int64)
            want = np.where(lamp_states(sc, nxt)[:, None], LAMP_ON_RGB[slot], LAMP_OFF_RGB[slot])
            np.testing.assert_array_equal(col, want)
            assert not col.flags.writeable
            snap, first = nxt, col
    assert kept > 300 and changed >= 1


def test_faces_are_wound_to_be_seen_from_outside(town02):
    """Back-face culling needs every visible face counter-clockwise from the camera: flat ground-level
    surfaces face up, solids are wound outwards (consistent winding, positive volume)."""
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
    from sumodrive.render.actors import template

    for kind in ("car", "van", "truck", "bus", "motorcycle", "bicycle", "pedestrian"):
        t = template(kind)
        comps = trimesh.Trimesh(t.vertices, t.faces, process=True).split(only_watertight=False)
        assert all(c.is_winding_consistent for c in comps)
        assert all(c.volume > 0.0 for c in comps if c.is_watertight)


def test_curbs_and_lamps_face_outwards():
    v, f = S.strip(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 0.2], [0.0, 0.3]]), 2.0, 0.0)
    assert np.all(S.face_normals(v, f)[:, 2] > 0.0)  # even where the strip folds over
    mesh = S.extrusion(np.array([[0.0, 0.0], [0.0, 3.0], [4.0, 3.0], [4.0, 0.0]]), 0.0, 2.0, bottom=True)  # CW
    v, f = mesh.vertices, mesh.faces
    n = S.face_normals(v, f)
    out = v[f].mean(axis=1) - (2.0, 1.5, 1.0)
    assert np.all(np.einsum("ij,ij->i", n, out) > 0.0)
    mb = S.MeshBuilder()
    S._light_head(mb, (0.0, 0.0, 0.0), 0.0, 0)  # traffic arriving along +x: the lamps face -x
    verts, faces, _, _, mat, _ = mb.arrays()
    lamp_n = S.face_normals(verts, faces[mat == S.MAT_LAMP])
    np.testing.assert_allclose(lamp_n, np.tile([-1.0, 0.0, 0.0], (len(lamp_n), 1)), atol=1e-9)


def test_car_cabin_is_a_narrowed_trimesh_box():
    from sumodrive.render.actors import GLASS_RGB, template

    t = template("car")
    glass = np.all(t.color == GLASS_RGB, axis=1) & (t.material == S.MAT_GLASS)
    assert glass.sum() == 8  # four slanted sides, open at the bottom
    v = t.vertices[t.faces[glass]]
    assert v[:, :, 2].min() == pytest.approx(0.55) and v[:, :, 2].max() == pytest.approx(1.0)
    roof = t.faces[np.all(t.vertices[t.faces][:, :, 2] == 1.0, axis=1)]
    np.testing.assert_allclose(t.vertices[roof].reshape(-1, 3).min(axis=0), [-0.25, -0.4, 1.0])
    np.testing.assert_allclose(t.vertices[roof].reshape(-1, 3).max(axis=0), [0.05, 0.4, 1.0])
    n = trimesh.Trimesh(t.vertices, t.faces, process=False).face_normals
    assert np.all(n[glass, 2] > 0.0)  # slanted inwards: the normals lean up


def test_build_actors_kernel_matches_numpy_reference(snapshot):
    from sumodrive.render.actors import build_actors_reference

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


def test_scene_cache_key_follows_the_code_that_builds_the_scene(tmp_path, monkeypatch):
    import sumodrive.render.scene as S

    extra = tmp_path / "builder.py"
    extra.write_text("a = 1\n")
    monkeypatch.setattr(S, "SCENE_CODE", (*S.SCENE_CODE, extra))
    before = S._source_digest("town02")
    assert S._source_digest("town02") == before
    extra.write_text("a = 2\n")
    assert S._source_digest("town02") != before

import math

import numpy as np
import pytest

from sumodrive.harness.core.types import CameraSpec, Pose, default_rig
from sumodrive.render.camera import intrinsics, world_to_camera
from sumodrive.render.raster import (
    RasterError,
    empty_buffers,
    rasterize,
    rasterize_reference,
    transform_points,
)

F_PX = 150.0 / math.tan(math.radians(30.0))  # 259.8076 px: 300 px wide, 60 deg
#: Identity intrinsics: a camera point (x, y, 1) lands at pixel coordinates (x, y).
K_UNIT = np.eye(3)


def cube_mesh(center, half_m):
    """Axis-aligned cube: (8, 3) vertices and (12, 3) faces, counter-clockwise seen from outside.

    Faces 0-1 are the y-min side, 2-3 y-max, 4-5 x-min, 6-7 x-max, 8-9 z-min, 10-11 z-max.
    """
    c = np.asarray(center, dtype=float)
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    verts = c + half_m * corners  # index = 4 ix + 2 iy + iz
    quads = [
        (0, 4, 5, 1),  # y-min, normal -y
        (2, 3, 7, 6),  # y-max
        (0, 1, 3, 2),  # x-min
        (4, 6, 7, 5),  # x-max
        (0, 2, 6, 4),  # z-min
        (1, 5, 7, 3),  # z-max
    ]
    faces = []
    for a, b, cc, d in quads:
        faces += [(a, b, cc), (a, cc, d)]
    faces = np.array(faces, dtype=np.int32)
    # Sanity: outward normals.
    n = np.cross(verts[faces[:, 1]] - verts[faces[:, 0]], verts[faces[:, 2]] - verts[faces[:, 0]])
    assert np.all(np.einsum("ij,ij->i", n, verts[faces[:, 0]] - c) > 0)
    return verts, faces


def _central():
    return default_rig()[1]


# --------------------------------------------------------------------------------------------
# hand-computed scenes
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("cull", [False, True])
def test_cube_ahead_covers_expected_pixel_square_at_exact_depth(cull):
    spec = _central()
    pose = Pose(100.0, 50.0, math.pi / 2)  # facing north
    # 1 m cube whose near face (the y-min side) is 10 m ahead, centred on the optical axis.
    verts, faces = cube_mesh((100.0, 60.5, 2.0), 0.5)
    vc = transform_points(verts, world_to_camera(pose, spec))
    depth, face = rasterize(vc, faces, intrinsics(spec), 300, 300, cull_backfaces=cull)
    # The near face spans u, v in 150 +- 0.5 f / 10 = [137.01, 162.99]: pixel centres 137.5..162.5.
    half = 0.5 * F_PX / 10.0
    assert 150 - half == pytest.approx(137.0096, abs=1e-4)
    covered = face >= 0
    rows, cols = np.nonzero(covered)
    assert covered.sum() == 26 * 26
    assert (rows.min(), rows.max(), cols.min(), cols.max()) == (137, 162, 137, 162)
    assert set(np.unique(face[covered]).tolist()) == {0, 1}  # the near face only
    np.testing.assert_allclose(depth[covered], 10.0, rtol=1e-6)
    assert np.all(np.isinf(depth[~covered]))
    assert np.all(face[~covered] == -1)


def _ground_plane():
    """Two triangles covering z = 0 for |x|, |y| <= 2000 m."""
    verts = np.array([[-2000, -2000, 0], [2000, -2000, 0], [2000, 2000, 0], [-2000, 2000, 0]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
    return verts, faces


def test_ground_plane_fills_lower_half_with_analytic_depth():
    spec = _central()
    m = world_to_camera(Pose(0.0, 0.0, 0.4), spec)
    verts, faces = _ground_plane()
    vc = transform_points(verts, m)
    assert (vc[:, 2] < 0).any() and (vc[:, 2] > 0).any()  # both triangles cross the near plane
    depth, face = rasterize(vc, faces, intrinsics(spec), 300, 300)
    assert np.all(face[:150] == -1) and np.all(np.isinf(depth[:150]))
    assert np.all(face[150:] >= 0)
    v = np.arange(150, 300)
    expected = 2.0 * F_PX / (v + 0.5 - 150.0)  # (150,) metres, the same along a row
    np.testing.assert_allclose(depth[150:], np.broadcast_to(expected[:, None], (150, 300)), rtol=2e-6)
    ref_depth, ref_face = rasterize_reference(vc, faces, intrinsics(spec), 300, 300)
    np.testing.assert_array_equal(face, ref_face)
    np.testing.assert_allclose(depth[150:], ref_depth[150:], rtol=1e-6)


@pytest.mark.parametrize(
    "tri, half_width",
    [
        # one vertex behind the camera: the clipped polygon is a quad (two triangles)
        (np.array([[-1.0, 1.0, 5.0], [1.0, 1.0, 5.0], [0.0, 1.0, -5.0]]), lambda z: (z + 5.0) / 10.0),
        # two vertices behind: one triangle remains
        (np.array([[-1.0, 1.0, -5.0], [0.0, 1.0, 5.0], [1.0, 1.0, -5.0]]), lambda z: (5.0 - z) / 10.0),
    ],
)
def test_triangle_crossing_near_plane_is_clipped_not_dropped(tri, half_width):
    K = intrinsics(_central())
    depth, face = rasterize(tri, np.array([[0, 1, 2]], dtype=np.int32), K, 300, 300, near_m=0.1)
    # Analytic: the ray through pixel (u, v) meets the plane y = 1 at z = f / (v + 0.5 - cy).
    v, u = np.meshgrid(np.arange(300) + 0.5, np.arange(300) + 0.5, indexing="ij")
    with np.errstate(divide="ignore"):
        z = np.where(v > 150.0, F_PX / (v - 150.0), np.inf)
    x = (u - 150.0) / F_PX * z
    inside = (z >= 0.1) & (z <= 5.0) & (np.abs(x) <= half_width(z))
    assert inside.sum() > 1000
    np.testing.assert_array_equal(face >= 0, inside)
    np.testing.assert_allclose(depth[inside], z[inside], rtol=2e-6)


def test_triangle_wholly_behind_is_skipped_and_offscreen_is_empty():
    K = intrinsics(_central())
    behind = np.array([[-1.0, 1.0, -5.0], [1.0, 1.0, -5.0], [0.0, -1.0, -0.2]])
    offscreen = np.array([[100.0, 1.0, 5.0], [101.0, 1.0, 5.0], [100.0, 2.0, 5.0]])
    faces = np.array([[0, 1, 2]], dtype=np.int32)
    for tri in (behind, offscreen):
        depth, face = rasterize(tri, faces, K, 300, 300)
        assert np.all(face == -1) and np.all(np.isinf(depth))


def test_huge_triangle_covers_whole_image():
    tri = np.array([[-1e4, -1e4, 3.0], [1e4, -1e4, 3.0], [0.0, 1e4, 3.0]])
    depth, face = rasterize(tri, np.array([[0, 1, 2]], dtype=np.int32), intrinsics(_central()), 300, 300)
    assert np.all(face == 0)
    np.testing.assert_allclose(depth, 3.0, rtol=1e-6)


def test_backface_culling_keeps_triangles_counter_clockwise_from_the_camera():
    # Seen from the lens (x right, y down) the order (0,0) -> (0,1) -> (1,1) is counter-clockwise.
    verts = np.array([[0.0, 0.0, 1.0], [0.0, 4.0, 1.0], [4.0, 4.0, 1.0]])
    front = np.array([[0, 1, 2]], dtype=np.int32)
    back = front[:, ::-1].copy()
    n_front = (rasterize(verts, front, K_UNIT, 8, 8, cull_backfaces=True)[1] >= 0).sum()
    n_back = (rasterize(verts, back, K_UNIT, 8, 8, cull_backfaces=True)[1] >= 0).sum()
    n_back_nocull = (rasterize(verts, back, K_UNIT, 8, 8)[1] >= 0).sum()
    # Pixel centres (i + .5, j + .5) inside [0, 4]^2 with i < j: the centres on the diagonal lie on a
    # right edge (the inside is to its left), which the top-left rule excludes: 3 + 2 + 1 = 6.
    assert n_front == 6 and n_back == 0 and n_back_nocull == 6


# --------------------------------------------------------------------------------------------
# fill rule
# --------------------------------------------------------------------------------------------


def _coverage_counts(verts, faces, K, w, h, near_m=0.1):
    """Per-pixel number of faces covering it, by rasterizing each face on its own: (H, W) int."""
    counts = np.zeros((h, w), dtype=int)
    for f in faces:
        counts += rasterize(verts, f[None], K, w, h, near_m=near_m)[1] >= 0
    return counts


@pytest.mark.parametrize("diagonal", [0, 1])
def test_quad_split_on_pixel_centres_covered_exactly_once(diagonal):
    # Corners and diagonal pass exactly through pixel centres.
    verts = np.array([[2.5, 2.5, 1.0], [7.5, 2.5, 1.0], [7.5, 7.5, 1.0], [2.5, 7.5, 1.0]])
    faces = np.array([[0, 1, 2], [0, 2, 3]] if diagonal == 0 else [[0, 1, 3], [1, 2, 3]], dtype=np.int32)
    counts = _coverage_counts(verts, faces, K_UNIT, 10, 10)
    expected = np.zeros((10, 10), dtype=int)
    expected[2:7, 2:7] = 1  # top and left edges included, bottom and right excluded
    np.testing.assert_array_equal(counts, expected)
    _, face = rasterize(verts, faces, K_UNIT, 10, 10)
    np.testing.assert_array_equal(face >= 0, expected == 1)


def test_fan_around_a_pixel_centre_covers_it_once():
    ring = [(1.5, 1.5), (5.5, 1.5), (9.5, 1.5), (9.5, 5.5), (9.5, 9.5), (5.5, 9.5), (1.5, 9.5), (1.5, 5.5)]
    verts = np.array([(5.5, 5.5, 1.0)] + [(x, y, 1.0) for x, y in ring])
    faces = np.array([[0, 1 + i, 1 + (i + 1) % 8] for i in range(8)], dtype=np.int32)
    counts = _coverage_counts(verts, faces, K_UNIT, 12, 12)
    expected = np.zeros((12, 12), dtype=int)
    expected[1:9, 1:9] = 1
    np.testing.assert_array_equal(counts, expected)


def test_perspective_grid_across_near_plane_no_gaps_no_double_cover():
    rng = np.random.default_rng(7)
    n = 12
    xs = np.linspace(-300.0, 300.0, n + 1)
    gx, gy = np.meshgrid(xs, xs, indexing="ij")
    jitter = rng.uniform(-15.0, 15.0, (2, n + 1, n + 1))
    jitter[:, [0, -1], :] = 0.0
    jitter[:, :, [0, -1]] = 0.0
    verts = np.stack([gx + jitter[0], gy + jitter[1], np.zeros_like(gx)], axis=-1).reshape(-1, 3)
    faces = []
    for i in range(n):
        for j in range(n):
            a, d = i * (n + 1) + j, i * (n + 1) + j + 1
            b, c = a + n + 1, d + n + 1
            faces += [(a, b, c), (a, c, d)] if (i + j) % 2 else [(a, b, d), (b, c, d)]
    faces = np.array(faces, dtype=np.int32)
    spec = CameraSpec("c", 90, 60, 60.0)
    vc = transform_points(verts, world_to_camera(Pose(3.0, -2.0, 0.7), spec))
    K = intrinsics(spec)
    counts = _coverage_counts(vc, faces, K, 90, 60)
    # Ground within 300 m: rows well below the horizon (v + 0.5 - 30 > 2 f / 250) are all covered.
    f = K[0, 0]
    rows_near = np.arange(60)[np.arange(60) + 0.5 - 30.0 > 2.0 * f / 250.0]
    assert rows_near.size > 20
    assert np.all(counts[rows_near] == 1)
    assert counts.max() == 1
    assert np.all(counts[:30] == 0)


# --------------------------------------------------------------------------------------------
# kernel against the numpy reference
# --------------------------------------------------------------------------------------------


def _random_scene(seed, n_tri=40):
    rng = np.random.default_rng(seed)
    centres = rng.uniform([-4.0, -3.0, -1.0], [4.0, 3.0, 12.0], (n_tri, 1, 3))
    verts = (centres + rng.normal(0.0, 1.5, (n_tri, 3, 3))).reshape(-1, 3)
    faces = np.arange(3 * n_tri, dtype=np.int32).reshape(n_tri, 3)
    return verts, faces


def _face_depth(verts, faces, f, K, w, h):
    return rasterize_reference(verts, faces[f : f + 1], K, w, h)[0]


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
@pytest.mark.parametrize("cull", [False, True])
def test_kernel_matches_reference_on_random_scenes(seed, cull):
    verts, faces = _random_scene(seed)
    assert (verts[:, 2] < 0.1).any()  # some triangles need clipping
    K = np.array([[40.0, 0.0, 32.0], [0.0, 38.0, 24.0], [0.0, 0.0, 1.0]])
    depth, face = rasterize(verts.astype(np.float32), faces, K, 64, 48, cull_backfaces=cull)
    ref_depth, ref_face = rasterize_reference(verts.astype(np.float32), faces, K, 64, 48, cull_backfaces=cull)
    assert (face >= 0).sum() > 200
    np.testing.assert_array_equal(np.isinf(depth), np.isinf(ref_depth))
    fin = np.isfinite(depth)
    np.testing.assert_allclose(depth[fin], ref_depth[fin], rtol=1e-6)
    for y, x in zip(*np.nonzero(face != ref_face), strict=True):  # only exact ties may differ
        da = _face_depth(verts, faces, face[y, x], K, 64, 48)[y, x]
        db = _face_depth(verts, faces, ref_face[y, x], K, 64, 48)[y, x]
        assert da == pytest.approx(db, rel=1e-6)


def test_several_meshes_share_one_z_buffer():
    va, fa = _random_scene(10, 20)
    vb, fb = _random_scene(11, 15)
    K = np.array([[40.0, 0.0, 32.0], [0.0, 40.0, 24.0], [0.0, 0.0, 1.0]])
    depth, face = empty_buffers(64, 48)
    out = rasterize(va, fa, K, 64, 48, depth_out=depth, face_out=face)
    assert out[0] is depth and out[1] is face
    rasterize(vb, fb, K, 64, 48, depth_out=depth, face_out=face, face_offset=len(fa))
    both_v = np.concatenate([va, vb])
    both_f = np.concatenate([fa, fb + len(va)])
    d1, f1 = rasterize(both_v, both_f, K, 64, 48)
    np.testing.assert_array_equal(face, f1)
    np.testing.assert_array_equal(depth, d1)
    assert (face >= len(fa)).any() and ((face >= 0) & (face < len(fa))).any()


def test_at_an_equal_depth_the_smaller_face_index_wins_whatever_the_order():
    """Two coplanar squares overlapping in the middle: the overlap belongs to the face with the
    smaller index, drawn first or last, in the kernel and in the reference (so the renderer may draw
    near chunks first)."""
    square = np.array([[-1.0, -1.0, 5.0], [1.0, -1.0, 5.0], [1.0, 1.0, 5.0], [-1.0, 1.0, 5.0]])
    quad = np.array([[0, 2, 1], [0, 3, 2]], np.int32)
    a, b = square + (-0.5, 0.0, 0.0), square + (0.5, 0.0, 0.0)
    K = np.array([[20.0, 0.0, 32.0], [0.0, 20.0, 24.0], [0.0, 0.0, 1.0]])
    results = []
    for draw in (rasterize, rasterize_reference):
        for first, second in (((a, 0), (b, 2)), ((b, 2), (a, 0))):
            depth, face = empty_buffers(64, 48)
            for verts, offset in (first, second):
                draw(verts, quad, K, 64, 48, depth_out=depth, face_out=face, face_offset=offset)
            results.append(face.copy())
    for face in results:
        np.testing.assert_array_equal(face, results[0])
    row = results[0][24]  # 4 px per metre: a covers columns 26-33, b 30-37
    assert row[31] in (0, 1) and row[33] in (0, 1)  # the overlap: a's faces
    assert row[36] in (2, 3) and row[27] in (0, 1)


def test_same_input_same_pixels():
    verts, faces = _random_scene(5)
    K = np.array([[40.0, 0.0, 32.0], [0.0, 40.0, 24.0], [0.0, 0.0, 1.0]])
    d1, f1 = rasterize(verts, faces, K, 64, 48)
    d2, f2 = rasterize(verts.copy(), faces.copy(), K, 64, 48)
    np.testing.assert_array_equal(d1, d2)
    np.testing.assert_array_equal(f1, f2)


def test_transform_points_applies_rotation_then_translation():
    m = np.eye(4)
    m[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    m[:3, 3] = [1, 2, 3]
    out = transform_points(np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 5.0]]), m)
    np.testing.assert_allclose(out, [[1.0, 3.0, 3.0], [-1.0, 2.0, 8.0]])


def test_bad_inputs_raise():
    verts = np.zeros((3, 3))
    faces = np.array([[0, 1, 2]], dtype=np.int32)
    with pytest.raises(RasterError):
        rasterize(verts, np.array([[0, 1, 3]], dtype=np.int32), K_UNIT, 4, 4)
    with pytest.raises(RasterError):
        rasterize(verts[:, :2], faces, K_UNIT, 4, 4)
    with pytest.raises(RasterError):
        rasterize(verts, faces, K_UNIT, 4, 4, near_m=0.0)
    with pytest.raises(RasterError):
        rasterize(verts, faces, K_UNIT, 4, 4, depth_out=np.zeros((4, 4)))
    with pytest.raises(RasterError):
        rasterize(verts, faces, K_UNIT, 4, 4, face_out=np.zeros((3, 4), dtype=np.int32))
    depth, face = rasterize(verts, np.zeros((0, 3), dtype=np.int32), K_UNIT, 4, 4)
    assert np.all(face == -1)

# SPDX-License-Identifier: Apache-2.0
"""Mesh attributes end to end: read -> Animation.attributes -> encode -> decode -> write ->
read, for OBJ (polygons, texture coordinates per corner, groups, materials, material library)
and PLY (colours); and bad attributes dicts refused with a message naming the key."""

import json

import numpy as np
import pytest

import ddcodec

# Two quads and a triangle over 7 vertices; a texture seam (vertex 1 has two vt), groups
# "left" / "right", materials "red" / "blue" (the triangle back to "red").
OBJ_FRAME = """mtllib scene.mtl
v 0 0 {z}
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0 {z}
v 2 1 0
v 3 0 0
vt 0 0
vt 0.5 0
vt 0.5 1
vt 0 1
vt 0.75 0
vt 1 0
vt 1 1
vt 0.25 0.125
g left
usemtl red
f 1/1 2/2 3/3 4/4
g right
usemtl blue
f 2/8 5/5 6/6 3/3
usemtl red
f 5/5 7/6 6/7
"""


def write_obj_folder(folder, frames=3):
    folder.mkdir()
    for f in range(frames):
        (folder / f"{f:04d}.obj").write_text(OBJ_FRAME.format(z=0.1 * f))


def assert_attributes_equal(got, want):
    """Equal labels, names and polygons (the texture coordinate table may be renumbered: its
    values per corner are compared by corner_texcoords)."""
    for key in ("polygon_sizes", "face_groups", "face_materials"):
        np.testing.assert_array_equal(got[key], want[key], err_msg=key)
    for key in ("group_names", "material_names", "material_library"):
        assert got[key] == want[key], key


def corner_texcoords(attributes):
    """The (u, v) of every triangle corner, (T, 3, 2): what is equal whatever the table."""
    return attributes["texcoords"][attributes["texcoord_indices"]]


@pytest.fixture
def obj_animation(tmp_path):
    write_obj_folder(tmp_path / "in")
    return ddcodec.read_animation(tmp_path / "in")


def test_obj_reader_fills_the_animation_attributes(obj_animation):
    a = obj_animation.attributes
    assert obj_animation.num_triangles == 5
    np.testing.assert_array_equal(a["polygon_sizes"], [4, 4, 3])
    assert a["polygon_sizes"].dtype == np.uint32
    assert a["group_names"] == ["left", "right"]
    assert a["material_names"] == ["red", "blue"]
    np.testing.assert_array_equal(a["face_groups"], [0, 0, 1, 1, 1])
    np.testing.assert_array_equal(a["face_materials"], [0, 0, 1, 1, 0])
    assert a["material_library"] == "scene.mtl"
    assert a["texcoords"].dtype == np.float32 and a["texcoord_indices"].shape == (5, 3)
    # Triangle 2 is the second quad's first fan triangle (c0 c1 c2): vt 8, 5, 6.
    np.testing.assert_array_equal(corner_texcoords(a)[2], [[0.25, 0.125], [0.75, 0], [1, 0]])
    assert "attributes" not in obj_animation.report  # one place: Animation.attributes


def test_obj_attributes_through_the_stream_and_back_to_obj(obj_animation, tmp_path):
    want = obj_animation.attributes
    data, stats = ddcodec.encode(obj_animation, texcoord_bits=0, keep_order="all")
    assert stats["polygons_triangulated"] == 0
    decoded = ddcodec.decode(data)
    assert_attributes_equal(decoded.attributes, want)
    np.testing.assert_array_equal(corner_texcoords(decoded.attributes), corner_texcoords(want))
    np.testing.assert_array_equal(decoded.faces, obj_animation.faces)
    assert_attributes_equal(ddcodec.FrameDecoder(data).attributes, want)
    info = ddcodec.inspect(data)
    assert any(chunk["name"] == "attributes" for chunk in info["chunks"]), info["chunks"]

    ddcodec.write_animation(tmp_path / "out", decoded)
    text = (tmp_path / "out" / "0000.obj").read_text()
    assert "mtllib scene.mtl" in text and "usemtl blue" in text and "g right" in text
    assert any(line.startswith("f ") and line.count("/") == 4 for line in text.splitlines())
    back = ddcodec.read_animation(tmp_path / "out")
    assert_attributes_equal(back.attributes, want)
    np.testing.assert_array_equal(corner_texcoords(back.attributes), corner_texcoords(want))


def test_encode_and_inspect_are_what_ddenc_and_ddinfo_give(tools, tmp_path):
    write_obj_folder(tmp_path / "in")
    stream = tmp_path / "a.ddm"
    tools.run("ddenc", tmp_path / "in", "-o", stream, "--quiet")
    data, _ = ddcodec.encode(ddcodec.read_animation(tmp_path / "in"))
    assert data == stream.read_bytes()
    printed = json.loads(tools.run("ddinfo", stream, "--json", "--verify"))
    assert printed["attributes"]["materials"] == 2  # the stream holds them
    assert ddcodec.inspect(data, verify=True)["attributes"] == printed["attributes"]


def test_quantized_texcoords_are_within_half_a_step(obj_animation):
    data, _ = ddcodec.encode(obj_animation, texcoord_bits=4, keep_order="all")
    got = corner_texcoords(ddcodec.decode(data).attributes)
    want = corner_texcoords(obj_animation.attributes)
    # The bounding box is [0, 1] x [0, 1]: 15 steps, at most half a step off (+ float error).
    assert np.abs(got - want).max() <= 0.5 / 15 + 1e-6
    assert np.abs(got - want).max() > 0  # 0.125 and 0.75 are not on the 4-bit grid


def test_attributes_argument_replaces_the_animation_own(obj_animation, tmp_path):
    positions, faces = obj_animation
    data, _ = ddcodec.encode(positions, faces, attributes={"face_groups": [1, 0, 0, 0, 0],
                                                           "group_names": ["a", "b"]})
    a = ddcodec.decode(data).attributes
    assert a["group_names"] == ["a", "b"] and a["polygon_sizes"].shape == (0,)
    assert sorted(a["face_groups"].tolist()) == [0, 0, 0, 0, 1]
    # Writers: attributes={} writes none even for an Animation that has some.
    ddcodec.write_animation(tmp_path / "bare", obj_animation, attributes={})
    text = (tmp_path / "bare" / "0000.obj").read_text()
    assert "vt " not in text and "usemtl" not in text


def test_ply_colours_round_trip(tmp_path):
    anim = ddcodec.procedural("tube", frames=4)
    rng = np.random.default_rng(3)
    colors = (rng.integers(0, 256, size=(anim.num_vertices, 4)) / 255).astype(np.float32)
    ddcodec.write_animation(tmp_path / "ply", anim, attributes={"colors": colors}, format="ply")
    read = ddcodec.read_animation(tmp_path / "ply")
    np.testing.assert_array_equal(read.attributes["colors"], colors)
    data, _ = ddcodec.encode(read, color_bits=8)
    decoded = ddcodec.decode(data)
    np.testing.assert_array_equal(decoded.attributes["colors"], colors)  # 8-bit colours exact
    ddcodec.write_animation(tmp_path / "ply2", decoded, format="ply")
    np.testing.assert_array_equal(
        ddcodec.read_animation(tmp_path / "ply2").attributes["colors"], colors)


def test_gltf_to_stream_to_gltf_keeps_the_attributes(obj_animation, tmp_path):
    ddcodec.write_gltf(tmp_path / "a.glb", obj_animation)
    gltf = ddcodec.read_animation(tmp_path / "a.glb")
    a = gltf.attributes
    assert a["material_names"] == ["red", "blue"] and len(a["group_names"]) == 2
    assert a["face_materials"].shape == (gltf.num_triangles,)
    data, _ = ddcodec.encode(gltf, texcoord_bits=0, keep_order="all")
    ddcodec.write_gltf(tmp_path / "b.glb", ddcodec.decode(data))
    back = ddcodec.read_animation(tmp_path / "b.glb")
    assert_attributes_equal(back.attributes, a)
    np.testing.assert_array_equal(corner_texcoords(back.attributes), corner_texcoords(a))
    np.testing.assert_array_equal(back.faces, gltf.faces)
    diagonal = np.linalg.norm(np.ptp(gltf.positions[0], axis=0))
    assert np.abs(back.positions - gltf.positions).max() < 1e-2 * diagonal


def test_point_cache_writes_its_base_mesh(obj_animation, tmp_path):
    ddcodec.write_point_cache(tmp_path / "a.pc2", obj_animation, mesh=tmp_path / "base.obj")
    back = ddcodec.read_animation(tmp_path / "a.pc2", mesh=tmp_path / "base.obj")
    np.testing.assert_array_equal(back.positions, obj_animation.positions)
    assert_attributes_equal(back.attributes, obj_animation.attributes)
    np.testing.assert_array_equal(corner_texcoords(back.attributes),
                                  corner_texcoords(obj_animation.attributes))
    # A failing cache (it exists, no overwrite) leaves no base mesh behind.
    with pytest.raises(ddcodec.IoError):
        ddcodec.write_point_cache(tmp_path / "a.pc2", obj_animation, mesh=tmp_path / "b.obj")
    assert not (tmp_path / "b.obj").exists()
    with pytest.raises(ValueError, match="both the point cache and its base mesh"):
        ddcodec.write_point_cache(tmp_path / "d.pc2", obj_animation, mesh=tmp_path / "d.pc2")
    ddcodec.write_point_cache(tmp_path / "c.mdd", obj_animation.positions)  # no mesh: no faces
    assert (tmp_path / "c.mdd").exists()


def test_animation_without_attributes_has_the_empty_layout():
    a = ddcodec.procedural("cloth", frames=2).attributes
    empty = ddcodec.empty_attributes()
    assert a.keys() == empty.keys()
    for key, value in empty.items():
        if isinstance(value, np.ndarray):
            assert a[key].shape == value.shape and a[key].dtype == value.dtype, key
    data, _ = ddcodec.encode(ddcodec.procedural("cloth", frames=2))
    assert ddcodec.decode(data).attributes["texcoords"].shape == (0, 2)


@pytest.mark.parametrize("attributes, error, words", [
    ({"texcoords": np.zeros((4, 3)), "texcoord_indices": np.zeros((5, 3))}, ValueError,
     "texcoords: expected shape (n, 2), got (4, 3)"),
    ({"colors": np.zeros((7, 2))}, ValueError, "colors: expected shape (vertices, 3 or 4)"),
    ({"face_groups": [0, 0, -1, 0, 0], "group_names": ["g"]}, ValueError,
     "face_groups: index -1 in row 2 is negative"),
    ({"face_groups": [0.5] * 5, "group_names": ["g"]}, TypeError, "face_groups: expected integer"),
    ({"group_names": "g"}, TypeError, "group_names: expected a list of str"),
    ({"material_library": 3}, TypeError, "material_library: expected str"),
    ({"texture": []}, ValueError, "unknown key 'texture'"),
    ([1, 2], TypeError, "attributes: expected a dict"),
    # The library's contract: indices in range, colours in [0, 1], sizes fitting the mesh.
    ({"face_groups": [0, 0, 3, 0, 0], "group_names": ["g"]}, ddcodec.InvalidInput,
     "triangle 2"),
    ({"colors": np.full((7, 3), 0.5) + np.eye(7, 3)}, ddcodec.InvalidInput, "vertex 0"),
    ({"texcoords": np.zeros((2, 2)), "texcoord_indices": np.full((5, 3), 2)},
     ddcodec.InvalidInput, "corner"),
    ({"polygon_sizes": [4, 4, 4]}, ddcodec.InvalidInput, "polygon"),
])
def test_bad_attributes_are_refused_naming_the_key(obj_animation, tmp_path, attributes, error,
                                                   words):
    positions, faces = obj_animation
    with pytest.raises(error) as raised:
        ddcodec.encode(positions, faces, attributes=attributes)
    assert words in str(raised.value)
    with pytest.raises(error):
        ddcodec.write_animation(tmp_path / "out", positions, faces, attributes=attributes)
    assert not (tmp_path / "out").exists()
    with pytest.raises(error):
        ddcodec.write_gltf(tmp_path / "out.glb", positions, faces, attributes=attributes)
    assert not (tmp_path / "out.glb").exists()

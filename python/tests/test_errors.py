# SPDX-License-Identifier: Apache-2.0
"""Every error family is raised by a crafted input, with the library's message and code; wrong
shapes and dtypes are ValueError / TypeError naming the argument; a corrupt stream never
crashes the interpreter."""

import random

import numpy as np
import pytest

import ddcodec
from ddcodec import StatusCode


@pytest.fixture(scope="module")
def stream(tube):
    return ddcodec.encode(tube)[0]


def test_invalid_input(tube):
    positions = tube.positions.copy()
    positions[3, 17, 1] = np.nan
    with pytest.raises(ddcodec.InvalidInput) as e:
        ddcodec.encode(positions, tube.faces)
    assert e.value.code == StatusCode.INVALID_ARGUMENT
    assert "frame 3, vertex 17" in e.value.message and isinstance(e.value, ValueError)
    faces = tube.faces.copy()
    faces[5, 2] = tube.num_vertices
    with pytest.raises(ddcodec.InvalidInput, match="range"):
        ddcodec.encode(tube.positions, faces)
    with pytest.raises(ddcodec.InvalidInput, match="basis_bits"):
        ddcodec.encode(tube, basis_bits=99)
    with pytest.raises(ddcodec.InvalidInput, match="laplacian"):
        ddcodec.encode(tube, laplacian="no-such-operator")
    with pytest.raises(ddcodec.InvalidInput, match="preset"):
        ddcodec.encode(tube, preset="tiny")


def test_io_errors(tmp_path, tube):
    with pytest.raises(ddcodec.IoError) as e:
        ddcodec.read_animation(tmp_path / "missing")
    assert "missing" in e.value.message and isinstance(e.value, OSError)
    (tmp_path / "taken").mkdir()
    (tmp_path / "taken" / "keep.txt").write_text("mine")
    with pytest.raises(ddcodec.IoError):
        ddcodec.write_animation(tmp_path / "taken", tube)
    assert [p.name for p in (tmp_path / "taken").iterdir()] == ["keep.txt"]


def test_a_bad_frame_is_named(tmp_path, tube):
    folder = tmp_path / "frames"
    ddcodec.write_animation(folder, tube)
    (folder / "0007.obj").write_text("v 0 0 0\nv 1 0 0\nf 1 2 3\n")
    with pytest.raises(ddcodec.InvalidInput, match="0007.obj"):
        ddcodec.read_animation(folder)


def test_corrupt_truncated_and_newer_streams(stream):
    flipped = bytearray(stream)
    flipped[len(stream) // 2] ^= 0x10
    with pytest.raises(ddcodec.CorruptStream) as e:
        ddcodec.decode(flipped)
    assert e.value.code == StatusCode.CORRUPT_DATA
    with pytest.raises(ddcodec.TruncatedStream) as e:
        ddcodec.decode(stream[:-1])
    assert isinstance(e.value, ddcodec.CorruptStream) and e.value.code == StatusCode.TRUNCATED
    newer = bytearray(stream)
    newer[4:6] = (999).to_bytes(2, "little")  # format_version (docs/FORMAT.md, "Container")
    with pytest.raises(ddcodec.UnsupportedVersion):
        ddcodec.FrameDecoder(bytes(newer))


def test_limit_exceeded(stream):
    with pytest.raises(ddcodec.LimitExceeded) as e:
        ddcodec.decode(stream, limits={"max_vertices": 10})
    assert e.value.code == StatusCode.LIMIT_EXCEEDED and "10" in e.value.message
    limits = ddcodec.DecoderLimits()
    limits.max_frames = 29  # the stream has 30
    with pytest.raises(ddcodec.LimitExceeded):
        ddcodec.FrameDecoder(stream, limits=limits)


def test_numerical_failure():
    # The smallest two-component mesh's 8-bit operator is singular (tests/codec, "automatic
    # weight bits"): forcing those bits makes the factorization fail.
    tiny = ddcodec.procedural("two-component", frames=6, resolution=4)
    with pytest.raises(ddcodec.NumericalFailure) as e:
        ddcodec.encode(tiny, basis_size=4, weight_bits=8)
    assert e.value.code == StatusCode.NUMERICAL_FAILURE and isinstance(e.value, ArithmeticError)


def test_wrong_shapes_and_dtypes_name_the_argument(tube):
    with pytest.raises(ValueError, match=r"positions: expected shape \(frames, vertices, 3\)"):
        ddcodec.encode(tube.positions[:, :, :2], tube.faces)
    with pytest.raises(TypeError, match="positions: expected float32 or float64"):
        ddcodec.encode(tube.positions.astype(np.int32), tube.faces)
    with pytest.raises(ValueError, match=r"faces: expected shape \(triangles, 3\)"):
        ddcodec.encode(tube.positions, tube.faces.reshape(-1))
    with pytest.raises(TypeError, match="faces: expected integer"):
        ddcodec.encode(tube.positions, tube.faces.astype(np.float32))
    with pytest.raises(ValueError, match="faces: index -1 in row 0 is negative"):
        ddcodec.encode(tube.positions, np.vstack([[[-1, 0, 1]], tube.faces]))
    with pytest.raises(TypeError, match="faces: required"):
        ddcodec.encode(tube.positions)
    with pytest.raises(TypeError, match="unexpected keyword argument 'basis'"):
        ddcodec.encode(tube, basis=3)
    with pytest.raises(TypeError, match="basis_size: expected an integer"):
        ddcodec.encode(tube, basis_size=2.5)
    with pytest.raises(ValueError, match="frame_names: expected 30 names"):
        ddcodec.encode(tube, frame_names=["a", "b"])
    with pytest.raises(ValueError, match="preset cannot be combined with a target"):
        ddcodec.encode(tube, preset="small", target_bpfv=1.0)
    with pytest.raises(ValueError, match="need a target"):
        ddcodec.encode(tube, effort=2)
    with pytest.raises(TypeError, match="data: expected bytes"):
        ddcodec.decode("not bytes")


def test_every_code_has_its_class():
    for code in StatusCode:
        if code == StatusCode.OK:
            continue
        error = ddcodec._errors.error_from_status(int(code), "m")
        assert isinstance(error, ddcodec.Error) and error.code == code and error.message == "m"


def test_no_prefix_and_no_bit_flip_crashes_the_interpreter(stream):
    for size in range(len(stream)):
        with pytest.raises(ddcodec.CorruptStream):
            ddcodec.decode(stream[:size])
    rng = random.Random(20)
    for _ in range(300):
        damaged = bytearray(stream)
        for _ in range(rng.randint(1, 4)):
            damaged[rng.randrange(len(damaged))] ^= 1 << rng.randrange(8)
        try:
            ddcodec.decode(bytes(damaged))
            ddcodec.FrameDecoder(bytes(damaged))
            ddcodec.inspect(bytes(damaged))
        except ddcodec.Error:
            pass


def test_point_cache_errors(tmp_path, tube):
    cache = tmp_path / "a.pc2"
    ddcodec.write_point_cache(cache, tube)
    with pytest.raises(ddcodec.IoError):
        ddcodec.write_point_cache(cache, tube)  # exists: overwrite=True replaces it
    ddcodec.write_point_cache(cache, tube, overwrite=True)
    with pytest.raises(ValueError, match="give mesh="):
        ddcodec.read_animation(cache)
    other = ddcodec.procedural("tube", frames=2, resolution=5)
    ddcodec.write_animation(tmp_path / "base", other)
    with pytest.raises(ddcodec.InvalidInput, match="a.pc2"):
        ddcodec.read_animation(cache, mesh=tmp_path / "base" / "0000.obj")
    cache.write_bytes(cache.read_bytes()[:-4])
    ddcodec.write_animation(tmp_path / "own", tube, frame_names=[f"f{i:02d}" for i in range(30)])
    with pytest.raises(ddcodec.InvalidInput, match="a.pc2"):
        ddcodec.read_animation(cache, mesh=tmp_path / "own" / "f00.obj")
    with pytest.raises(ddcodec.InvalidInput, match="pc3"):
        ddcodec.write_point_cache(tmp_path / "x.pc3", tube)


def test_gltf_errors(tmp_path, tube):
    path = tmp_path / "a.glb"
    ddcodec.write_gltf(path, tube)
    with pytest.raises(ddcodec.IoError, match="exists"):
        ddcodec.write_gltf(path, tube)
    ddcodec.write_gltf(path, tube, fps=12, overwrite=True)
    with pytest.raises(ddcodec.InvalidInput, match="fps"):
        ddcodec.write_gltf(tmp_path / "b.glb", tube, fps=0)
    long = ddcodec.procedural("tube", frames=2049, resolution=4)
    with pytest.raises(ddcodec.InvalidInput, match="2048"):
        ddcodec.write_gltf(tmp_path / "c.glb", long)
    with pytest.raises(ddcodec.IoError):
        ddcodec.write_gltf(tmp_path / "missing" / "d.glb", tube)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.glb"]


def test_assimp_inputs_are_routed_and_their_errors_name_the_file(tmp_path):
    garbage = tmp_path / "x.fbx"
    garbage.write_bytes(b"not an FBX file at all\n" * 4)
    # With Assimp the importer refuses it; without, the library says it has no Assimp.
    expected = "Assimp cannot read it" if ddcodec.has_assimp else "without Assimp"
    with pytest.raises(ddcodec.InvalidInput, match=expected) as refused:
        ddcodec.read_animation(garbage)
    assert str(garbage) in str(refused.value)
    with pytest.raises(ValueError, match="mesh= is for point caches"):
        ddcodec.read_animation(garbage, mesh=tmp_path / "base.obj")
    with pytest.raises(ValueError, match="scenes read with Assimp"):
        ddcodec.read_animation(tmp_path, fps=10)

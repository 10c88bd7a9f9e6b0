# SPDX-License-Identifier: Apache-2.0
"""Arrays in and out: C-contiguous float32 input is read in place (no copy), other inputs are
converted, outputs own their memory."""

import ctypes
import gc
import threading

import numpy as np
import pytest

import ddcodec


class _MallInfo2(ctypes.Structure):
    _fields_ = [(name, ctypes.c_size_t) for name in (
        "arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks",
        "fordblks", "keepcost")]


def _heap_in_use():
    """Bytes the C heap has handed out (glibc mallinfo2: small blocks plus mmap'ed ones)."""
    libc = ctypes.CDLL(None)
    libc.mallinfo2.restype = _MallInfo2
    info = libc.mallinfo2()
    return info.uordblks + info.hblkhd


def _peak_heap_during(call):
    """Highest heap use seen while `call` runs, sampled from this thread (the call releases
    the GIL), above the use before it."""
    gc.collect()
    before = _heap_in_use()
    peak = [before]
    done = threading.Event()

    def run():
        call()
        done.set()

    worker = threading.Thread(target=run)
    worker.start()
    while not done.wait(0.0005):
        peak[0] = max(peak[0], _heap_in_use())
    worker.join()
    return peak[0] - before


@pytest.fixture(scope="module")
def big_cloth():
    # 40 frames x 16641 vertices: 8.0 MB of float32 positions, small model (low rank).
    return ddcodec.procedural("cloth", frames=40, resolution=128)


def test_float32_input_is_not_copied(big_cloth):
    try:
        ctypes.CDLL(None).mallinfo2
    except AttributeError:
        pytest.skip("glibc without mallinfo2")
    positions32 = big_cloth.positions
    assert positions32.dtype == np.float32 and positions32.flags.c_contiguous
    positions64 = positions32.astype(np.float64)
    input_bytes = positions32.nbytes
    options = {"preset": "small", "threads": 1}
    in_place = _peak_heap_during(lambda: ddcodec.encode(positions32, big_cloth.faces, **options))
    converted = _peak_heap_during(lambda: ddcodec.encode(positions64, big_cloth.faces, **options))
    # float64 input must be converted to a float32 copy (input_bytes) that lives through the
    # encode; float32 input must not be: the difference is that copy.
    assert converted - in_place > 0.8 * input_bytes, (in_place, converted, input_bytes)


def test_float64_and_strided_inputs_give_the_same_bytes(tube):
    reference, _ = ddcodec.encode(tube.positions, tube.faces)
    as64, _ = ddcodec.encode(tube.positions.astype(np.float64), tube.faces)
    wider = np.zeros((tube.num_frames, tube.num_vertices, 4), dtype=np.float32)
    wider[:, :, :3] = tube.positions
    strided, _ = ddcodec.encode(wider[:, :, :3], tube.faces)  # not C-contiguous
    faces64, _ = ddcodec.encode(tube.positions, tube.faces.astype(np.int64))
    as_list, _ = ddcodec.encode(tube.positions.tolist(), tube.faces.tolist())
    assert as64 == reference and strided == reference and faces64 == reference
    assert as_list == reference


def test_a_slice_of_frames_is_an_animation(tube):
    part = tube.positions[10:20]  # a view into the array, C-contiguous
    assert np.shares_memory(part, tube.positions) and part.flags.c_contiguous
    copy = np.array(part)
    assert ddcodec.encode(part, tube.faces)[0] == ddcodec.encode(copy, tube.faces)[0]


def oriented_face_set(faces):
    """The faces each rotated to start at its smallest index, sorted: the same for two lists
    of the same oriented triangles in any order and rotation."""
    faces = np.asarray(faces)
    first = np.argmin(faces, axis=1)
    rows = np.arange(len(faces))
    rotated = np.stack([faces[rows, (first + k) % 3] for k in range(3)], axis=1)
    return rotated[np.lexsort(rotated.T[::-1])]


def test_outputs_own_their_memory(tube):
    data, _ = ddcodec.encode(tube)
    decoded = ddcodec.decode(data)
    assert decoded.positions.dtype == np.float32 and decoded.faces.dtype == np.int32
    assert decoded.positions.shape == tube.positions.shape
    assert decoded.positions.base is not None  # the library's buffer, not a copy of it
    decoder = ddcodec.FrameDecoder(data)
    frame = decoder.frame(3)
    del decoder
    gc.collect()
    np.testing.assert_array_equal(frame, decoded.positions[3])
    # The default order mode keeps the vertices; the faces come in the coder's order.
    assert ddcodec.peek(data)["order"] == "vertices"
    np.testing.assert_array_equal(oriented_face_set(decoded.faces), oriented_face_set(tube.faces))
    exact, _ = ddcodec.encode(tube, keep_order="all")
    np.testing.assert_array_equal(ddcodec.decode(exact).faces, tube.faces)


def test_frame_decoder_gives_frames_and_ranges(tube):
    data, _ = ddcodec.encode(tube)
    everything = ddcodec.decode(data).positions
    decoder = ddcodec.FrameDecoder(data)
    assert len(decoder) == 30 and decoder.num_vertices == tube.num_vertices
    np.testing.assert_array_equal(decoder.frame(10), everything[10])
    np.testing.assert_array_equal(decoder.frame(-1), everything[-1])
    np.testing.assert_array_equal(decoder.frames(20, 25), everything[20:25])
    np.testing.assert_array_equal(decoder[5:9], everything[5:9])
    np.testing.assert_array_equal(decoder[::7], everything[::7])
    assert decoder.frames(25, 20).shape == (0, tube.num_vertices, 3)
    np.testing.assert_array_equal(ddcodec.decode(data, 4, 3).positions, everything[4:7])
    with pytest.raises(IndexError):
        decoder.frame(30)
    with pytest.raises(TypeError):
        decoder.frame(1.5)


def test_write_then_read_gives_the_same_animation(tube, tmp_path):
    for format in ddcodec.mesh_formats:
        folder = tmp_path / format
        ddcodec.write_animation(folder, tube, format=format)
        read = ddcodec.read_animation(folder)
        np.testing.assert_array_equal(read.positions, tube.positions)
        np.testing.assert_array_equal(read.faces, tube.faces)


def test_point_cache_round_trip(tube, tmp_path):
    ddcodec.write_animation(tmp_path / "base", tube)
    for format in ("pc2", "mdd"):
        cache = tmp_path / f"tube.{format}"
        ddcodec.write_point_cache(cache, tube.positions)
        read = ddcodec.read_animation(cache, mesh=tmp_path / "base" / "0000.obj")
        np.testing.assert_array_equal(read.positions, tube.positions)
        np.testing.assert_array_equal(read.faces, tube.faces)
        assert read.report["num_frames"] == 30


def test_read_reports_the_attributes(tube, tmp_path):
    # A folder of OBJ frames written from arrays: no attributes, empty arrays of the right shape.
    ddcodec.write_animation(tmp_path / "folder", tube)
    empty = ddcodec.read_animation(tmp_path / "folder").attributes
    assert empty["texcoords"].shape == (0, 2) and empty["texcoords"].dtype == np.float32
    assert empty["texcoord_indices"].shape == (0, 3)
    assert empty["colors"].shape == (0, 0)
    assert empty["face_groups"].shape == (0,) and empty["group_names"] == []
    assert empty["material_library"] == ""
    # A glTF file: one group (the written file's unnamed mesh 0) over every face.
    ddcodec.write_gltf(tmp_path / "tube.glb", tube)
    attributes = ddcodec.read_animation(tmp_path / "tube.glb").attributes
    assert attributes["face_groups"].dtype == np.uint32
    np.testing.assert_array_equal(attributes["face_groups"], np.zeros(tube.num_triangles))
    assert attributes["group_names"] == ["mesh0"]
    assert attributes["face_materials"].shape == (0,) and attributes["material_names"] == []

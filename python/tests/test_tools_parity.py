# SPDX-License-Identifier: Apache-2.0
"""The module gives what the tools give: the same bytes as ddenc for the same request, the
same positions as dddec, the same report as ddinfo --json and ddcmp --json."""

import json
from pathlib import Path

import numpy as np
import pytest

import ddcodec


def test_procedural_is_what_ddgen_writes(cloth_folder):
    made = ddcodec.procedural("cloth", frames=24, resolution=12)
    read = ddcodec.read_animation(cloth_folder)
    assert read.positions.dtype == np.float32 and read.positions.shape == (24, 169, 3)
    np.testing.assert_array_equal(made.positions, read.positions)  # bit for bit
    np.testing.assert_array_equal(made.faces, read.faces)
    assert read.frame_names == [f"{i:04d}" for i in range(24)]
    assert read.report["num_vertices"] == 169 and read.report["num_components"] == 1


@pytest.mark.parametrize("ddenc_args, keywords", [
    ([], {}),
    (["--preset", "small", "--laplacian", "mv-average"], {"preset": "small",
                                                          "laplacian": "mv-average"}),
    (["--basis-size", 6, "--basis-bits", 12, "--delta-step", 0.004, "--anchors", 5,
      "--laplacian", "dd-asym"],
     {"basis_size": 6, "basis_bits": 12, "delta_step": 0.004, "anchor_count": 5,
      "laplacian": "dd-asym"}),
    (["--no-keep-order", "--laplacian", "tutte"], {"keep_order": "none",
                                                   "laplacian": "tutte"}),
    (["--keep-order", "all"], {"keep_order": "all"}),
    (["--target-bpfv", 3.0], {"target_bpfv": 3.0}),
    (["--target-kg", 1.0, "--basis-bits", 12, "--effort", 0], {"target_kg": 1.0,
                                                               "basis_bits": 12, "effort": 0}),
], ids=["default", "preset", "explicit", "no-keep-order", "keep-order-all", "target-bpfv",
        "target-kg"])
def test_encode_gives_the_bytes_of_ddenc(tools, cloth_folder, tmp_path, ddenc_args, keywords):
    stream = tmp_path / "tool.ddm"
    tools.run("ddenc", cloth_folder, "-o", stream, "--quiet", *ddenc_args)
    data, stats = ddcodec.encode(ddcodec.read_animation(cloth_folder), **keywords)
    assert data == stream.read_bytes()
    assert stats["total_bytes"] == len(data)
    assert stats["total_bpfv"] == pytest.approx(8 * len(data) / (24 * 169))
    if any(k.startswith("target") for k in keywords):
        assert stats["rate_control"]["trials"], "rate control ran no trial"


def test_decode_gives_the_positions_of_dddec(tools, cloth_folder, tmp_path):
    stream = tmp_path / "a.ddm"
    tools.run("ddenc", cloth_folder, "-o", stream, "--quiet")
    tools.run("dddec", stream, "-o", tmp_path / "decoded", "--quiet")
    by_tool = ddcodec.read_animation(tmp_path / "decoded")
    decoded = ddcodec.decode(stream.read_bytes())
    np.testing.assert_array_equal(decoded.positions, by_tool.positions)
    np.testing.assert_array_equal(decoded.faces, by_tool.faces)
    assert decoded.frame_names == by_tool.frame_names


def test_inspect_is_what_ddinfo_prints(tools, cloth_folder, tmp_path):
    stream = tmp_path / "a.ddm"
    tools.run("ddenc", cloth_folder, "-o", stream, "--quiet")
    printed = json.loads(tools.run("ddinfo", stream, "--json"))
    del printed["file"]
    report = ddcodec.inspect(stream.read_bytes())
    assert report.keys() == printed.keys()
    for key, value in printed.items():
        if key == "chunks":
            assert len(report[key]) == len(value)
            for mine, theirs in zip(report[key], value):
                assert mine.keys() == theirs.keys()
                assert mine["bpfv"] == pytest.approx(theirs["bpfv"], rel=1e-8)
                assert {k: v for k, v in mine.items() if k != "bpfv"} == \
                    {k: v for k, v in theirs.items() if k != "bpfv"}
        elif isinstance(value, float):
            assert report[key] == pytest.approx(value, rel=1e-8), key
        else:
            assert report[key] == value, key
    verified = ddcodec.inspect(stream.read_bytes(), verify=True)
    assert verified["decoded"] is True and verified["decode_seconds"] >= 0
    peeked = ddcodec.peek(stream.read_bytes())
    assert peeked["frames"] == 24 and peeked["order"] == "vertices"  # the default


def test_compare_is_what_ddcmp_reports(tools, cloth_folder, tmp_path):
    stream = tmp_path / "a.ddm"
    tools.run("ddenc", cloth_folder, "-o", stream, "--quiet", "--preset", "small")
    printed = json.loads(tools.run("ddcmp", cloth_folder, stream, "--json"))
    original = ddcodec.read_animation(cloth_folder)
    report = ddcodec.compare(original, ddcodec.decode(stream.read_bytes()))
    for key in ("kg", "sted", "rmse", "max_error"):
        assert report[key] == pytest.approx(printed[key], rel=1e-8), key
    assert report["frame_kg"].shape == (24,)


def test_point_caches_are_what_the_tools_read_and_write(tools, cloth_folder, tmp_path):
    stream = tmp_path / "a.ddm"
    tools.run("ddenc", cloth_folder, "-o", stream, "--quiet")
    data = stream.read_bytes()
    decoded = ddcodec.decode(data)
    for format in ("pc2", "mdd"):
        cache = tmp_path / f"by_tool.{format}"
        tools.run("dddec", stream, "-o", cache, "--quiet")  # the cache and by_tool.obj
        mine = tmp_path / f"mine.{format}"
        ddcodec.write_point_cache(mine, decoded)
        assert mine.read_bytes() == cache.read_bytes()
        read = ddcodec.read_animation(cache, mesh=tmp_path / "by_tool.obj")
        np.testing.assert_array_equal(read.positions, decoded.positions)
        np.testing.assert_array_equal(read.faces, decoded.faces)
        again = tmp_path / f"again.{format}.ddm"
        tools.run("ddenc", cache, "--mesh", tmp_path / "by_tool.obj", "-o", again, "--quiet")
        assert ddcodec.encode(read)[0] == again.read_bytes()
        (tmp_path / "by_tool.obj").unlink()


def test_gltf_is_what_dddec_writes(tools, cloth_folder, tmp_path):
    stream = tmp_path / "a.ddm"
    tools.run("ddenc", cloth_folder, "-o", stream, "--quiet")
    decoded = ddcodec.decode(stream.read_bytes())
    by_tool = tmp_path / "by_tool.glb"
    tools.run("dddec", stream, "-o", by_tool, "--fps", "24", "--quiet")
    mine = tmp_path / "mine.glb"
    ddcodec.write_gltf(mine, decoded, fps=24)
    assert mine.read_bytes() == by_tool.read_bytes()
    assert mine.read_bytes()[:4] == b"glTF"


def test_frame_times_travel_like_the_tools_carry_them(tools, cloth_folder, tmp_path):
    # MDD times -> stream -> decode / FrameDecoder / inspect / glTF key times, as with the tools.
    read = ddcodec.read_animation(cloth_folder)
    assert read.frame_times.shape == (0,)  # a folder has no times
    times = 0.5 + np.arange(read.num_frames) / 24.0
    mdd = tmp_path / "timed.mdd"
    ddcodec.write_point_cache(mdd, read, frame_times=times)
    ddcodec.write_animation(tmp_path / "base", read.positions[:1], read.faces)
    base = next((tmp_path / "base").iterdir())
    cached = ddcodec.read_animation(mdd, mesh=base)
    np.testing.assert_array_equal(cached.frame_times, times.astype(np.float32))
    stream = tmp_path / "timed.ddm"
    tools.run("ddenc", mdd, "--mesh", base, "-o", stream, "--quiet")
    data = stream.read_bytes()
    assert ddcodec.encode(cached)[0] == data
    decoded = ddcodec.decode(data)
    np.testing.assert_allclose(decoded.frame_times, cached.frame_times, rtol=2**-23)
    np.testing.assert_array_equal(ddcodec.FrameDecoder(data).frame_times, decoded.frame_times)
    assert ddcodec.inspect(data)["frame_times"] == list(decoded.frame_times)
    np.testing.assert_array_equal(ddcodec.decode(data, 3, 2).frame_times, decoded.frame_times[3:5])
    by_tool, mine = tmp_path / "by_tool.glb", tmp_path / "mine.glb"
    tools.run("dddec", stream, "-o", by_tool, "--quiet")
    ddcodec.write_gltf(mine, decoded)
    assert mine.read_bytes() == by_tool.read_bytes()
    with pytest.raises(ddcodec.InvalidInput, match="times must increase"):
        ddcodec.encode(read, frame_times=times[::-1])
    with pytest.raises(ValueError, match="expected 24 times"):
        ddcodec.encode(read, frame_times=times[:3])


SHARED_GLTF = Path(__file__).resolve().parents[3] / "shared" / "datasets" / "gltf"


@pytest.mark.parametrize("name", ["Flamingo.glb", "Fox.glb"])
def test_gltf_input_is_what_ddenc_reads(tools, tmp_path, name):
    source = SHARED_GLTF / name
    if not source.exists():
        pytest.skip(f"{source} absent (../shared/datasets/gltf)")
    stream = tmp_path / "tool.ddm"
    tools.run("ddenc", source, "-o", stream, "--quiet", "--fps", 10)
    anim = ddcodec.read_animation(source, fps=10)
    assert anim.report["welded_vertex_of_input"].max() == anim.num_vertices - 1
    attributes = anim.attributes
    assert attributes["face_groups"].shape == (anim.num_triangles,)
    assert attributes["face_groups"].max() < len(attributes["group_names"])
    assert attributes["texcoord_indices"].shape == (anim.num_triangles, 3)
    assert attributes["texcoord_indices"].max() < attributes["texcoords"].shape[0]
    assert ddcodec.encode(anim)[0] == stream.read_bytes()
    with pytest.raises(ddcodec.InvalidInput, match="walk"):
        ddcodec.read_animation(source, animation="walk")

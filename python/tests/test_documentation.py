# SPDX-License-Identifier: Apache-2.0
"""Every public name is documented, and help(ddcodec) covers the whole API."""

import inspect
import pydoc

import ddcodec


def _public_members(cls):
    return [(name, member) for name, member in vars(cls).items() if not name.startswith("_")]


def test_every_public_function_class_and_method_has_a_docstring():
    missing = []
    for name in ddcodec.__all__:
        obj = getattr(ddcodec, name)
        if inspect.isfunction(obj) or inspect.isclass(obj) or inspect.isbuiltin(obj):
            if not (obj.__doc__ or "").strip():
                missing.append(name)
        if inspect.isclass(obj) and obj.__module__.startswith("ddcodec._api"):
            for member_name, member in _public_members(obj):
                doc = getattr(member, "__doc__", None)
                if callable(member) or isinstance(member, property):
                    if not (doc or "").strip():
                        missing.append(f"{name}.{member_name}")
    assert not missing, f"undocumented: {missing}"


def test_help_reads_like_the_cli_section():
    text = pydoc.render_doc(ddcodec, renderer=pydoc.plaintext)
    for function in ("read_animation", "write_animation", "procedural", "encode", "decode",
                     "FrameDecoder", "compare", "inspect", "peek", "empty_attributes"):
        assert function in ddcodec.__doc__, function
    for keyword in ddcodec.EncoderOptions._fields + ("target_bpfv", "target_kg", "preset"):
        assert keyword in ddcodec.__doc__, keyword
    assert "InvalidInput" in text and "CorruptStream" in text


def test_keywords_are_the_cxx_field_names():
    assert ddcodec.EncoderOptions._fields == (
        "laplacian", "basis_size", "target_pca_kg", "basis_bits", "delta_step", "delta_bits",
        "anchor_count", "weight_bits", "dd_ridge", "average_frame_bits", "keep_order",
        "texcoord_bits", "color_bits", "threads")
    assert "max_trials" in ddcodec.RateControlOptions._fields
    assert [p["name"] for p in ddcodec.presets()] == ["small", "balanced", "high"]
    assert "dd" in ddcodec.laplacians() and "mv-average" in ddcodec.laplacians()

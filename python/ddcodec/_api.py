# SPDX-License-Identifier: Apache-2.0
"""The functions of the ddcodec package (documented in the package docstring and each
function's own)."""

import os
import time

import numpy as np

from . import _ddcodec
from ._errors import InvalidInput
from ._arguments import (assign_fields, attributes_dict, faces_array, frame_index,
                         frame_names_list, frame_times_list, positions_array, split_keywords,
                         stream_bytes)

_ALL_FRAMES = 2**32 - 1  # DecodeFrames' "every frame"
_TARGET_KEYWORDS = {"target_bpfv": "bpfv", "target_kg": "kg", "target_sted": "sted"}


class Animation:
    """An animated triangle mesh: ``positions`` float32 (F, V, 3), ``faces`` int32 (T, 3),
    ``frame_names`` (one str per frame, or empty), ``frame_times`` (float64 (F,): when each
    frame is shown, in seconds, increasing; or empty (0,) when unknown), ``attributes``
    (what the mesh carries besides positions, the same in every frame: a dict, see
    empty_attributes(); its arrays are empty when there are none) and, when read from files,
    ``report`` (what the reader found: counts, components, boundary and non-manifold edges).

    Unpacks as ``positions, faces = animation``.
    """

    __slots__ = ("positions", "faces", "frame_names", "frame_times", "report", "attributes")

    def __init__(self, positions, faces, frame_names=(), report=None, frame_times=(),
                 attributes=None):
        self.positions = positions
        self.faces = faces
        self.frame_names = list(frame_names)
        self.frame_times = np.asarray(frame_times, dtype=np.float64).reshape(-1)
        self.report = report
        self.attributes = empty_attributes() if attributes is None else attributes

    @property
    def num_frames(self):
        """F, the number of frames."""
        return self.positions.shape[0]

    @property
    def num_vertices(self):
        """V, the number of vertices."""
        return self.positions.shape[1]

    @property
    def num_triangles(self):
        """T, the number of triangles."""
        return self.faces.shape[0]

    def __iter__(self):
        return iter((self.positions, self.faces))

    def __repr__(self):
        return (f"Animation({self.num_frames} frames x {self.num_vertices} vertices, "
                f"{self.num_triangles} triangles)")


def empty_attributes():
    """The attributes dict of a mesh that has none (the layout of ddc::MeshAttributes,
    ddcodec/mesh_attributes.h, keys its field names): ``polygon_sizes`` uint32 (P,) (the
    input's polygons, when some had more than 3 corners: their fans c0 ci ci+1 are the
    triangles in order), ``texcoords`` float32 (N, 2) and ``texcoord_indices`` uint32 (T, 3)
    (the (u, v) of each triangle corner), ``colors`` float32 (V, 3 or 4) in [0, 1],
    ``face_groups`` and ``face_materials`` uint32 (T,) indexing the lists of str
    ``group_names`` and ``material_names``, and ``material_library`` (OBJ mtllib) str."""
    return {"polygon_sizes": np.empty(0, np.uint32), "texcoords": np.empty((0, 2), np.float32),
            "texcoord_indices": np.empty((0, 3), np.uint32),
            "colors": np.empty((0, 0), np.float32), "face_groups": np.empty(0, np.uint32),
            "group_names": [], "face_materials": np.empty(0, np.uint32), "material_names": [],
            "material_library": ""}


def _attributes_argument(positions, attributes):
    """The attributes dict checked (attributes_dict): as given, else an Animation's own."""
    if attributes is None and isinstance(positions, Animation):
        attributes = positions.attributes
    return attributes_dict(attributes)


def _animation_arguments(positions, faces, frame_names):
    """(positions, faces, frame_names) from an Animation or from arrays."""
    if isinstance(positions, Animation):
        animation = positions
        faces = animation.faces if faces is None else faces
        frame_names = animation.frame_names if frame_names is None else frame_names
        positions = animation.positions
    return positions, faces, frame_names


def _frame_times_argument(positions, frame_times):
    """frame_times as given, else an Animation's own, else none."""
    if frame_times is None and isinstance(positions, Animation):
        return positions.frame_times
    return frame_times


def _decoder_limits(limits):
    """DecoderLimits from None (the defaults), a DecoderLimits, or a dict of its fields."""
    if limits is None:
        return _ddcodec.DecoderLimits()
    if isinstance(limits, _ddcodec.DecoderLimits):
        return limits
    if isinstance(limits, dict):
        (fields,) = split_keywords(limits, "limits", _ddcodec.DecoderLimits)
        return assign_fields(_ddcodec.DecoderLimits(), fields, "limits")
    raise TypeError(f"limits: expected a DecoderLimits or a dict, got {type(limits).__name__}")


def _metric_options(keywords, owner):
    """MetricOptions from threads= and the StedOptions fields (spatial_width=, ...)."""
    metric_fields, sted_fields = split_keywords(keywords, owner, _ddcodec.MetricOptions,
                                                _ddcodec.StedOptions)
    options = _ddcodec.MetricOptions()
    sted = metric_fields.pop("sted", None)
    if sted is not None:
        if not isinstance(sted, dict):
            raise TypeError(f"{owner}: sted: expected a dict of StedOptions fields")
        sted_fields = {**sted, **sted_fields}
    assign_fields(options, metric_fields, owner)
    sted_options = options.sted
    (checked,) = split_keywords(sted_fields, owner, _ddcodec.StedOptions)
    assign_fields(sted_options, checked, owner)
    options.sted = sted_options
    return options


_POINT_CACHE_SUFFIXES = (".pc2", ".mdd")


def read_animation(path, *, mesh=None, animation=None, fps=None, threads=0):
    """Reads an animation, as ddenc does: a folder with one OBJ, PLY or OFF file per frame
    (frames in natural order of their names, which become ``frame_names``); a glTF 2.0 file
    (.glb, .gltf: morph targets, skins, Draco primitives; ``animation=`` its name or index,
    default the first; ``fps=`` sampling rate, default the keyframe times); an FBX, Collada
    (.dae) or other scene Assimp imports (when the library was built with it:
    ``ddcodec.has_assimp``; same ``animation=`` and ``fps=``); a point cache
    (.pc2, .mdd) with ``mesh=`` the base mesh file that gives the connectivity; or one mesh
    file as a one-frame animation. Polygons are fan-triangulated.

    Returns an Animation with ``report``, ``attributes`` and, for glTF and Assimp scenes and
    MDD caches, ``frame_times``. ``attributes`` is what the input carries besides positions
    (layout: empty_attributes(); empty arrays for what it lacks), from frame 0's file (later
    frames' attributes are neither read nor compared): OBJ fills polygons, texcoords, groups,
    materials and the material library, PLY polygons, texcoords and colours, OFF polygons;
    glTF and Assimp fill texcoords, colours, groups (one per primitive / mesh) and
    materials. For them the report also holds
    ``welded_vertex_of_input`` (the vertex each input vertex became: coincident vertices are
    welded). Raises IoError (missing or unreadable path) or
    InvalidInput (parse error, mismatched frames or point counts, NaN coordinate, ...),
    naming the file.
    """
    path = str(path)
    scene_reader = (_ddcodec.read_gltf if _ddcodec.is_gltf_path(path) else
                    _ddcodec.read_assimp if _ddcodec.is_assimp_path(path) else None)
    if scene_reader is not None:
        if mesh is not None:
            raise ValueError(f"{path}: mesh= is for point caches; a scene file has its own")
        chosen = "" if animation is None else str(animation)
        return Animation(*scene_reader(path, chosen, float(fps or 0)))
    if animation is not None or fps is not None:
        raise ValueError(f"{path}: animation= and fps= are for glTF files (.glb, .gltf) and "
                         "scenes read with Assimp (.fbx, .dae, ...)")
    if mesh is not None:
        read = _ddcodec.read_point_cache(path, str(mesh), threads)
    elif path.lower().endswith(_POINT_CACHE_SUFFIXES):
        raise ValueError(f"{path}: a point cache holds no faces: give mesh= (the base mesh "
                         "file)")
    else:
        read = _ddcodec.read_animation(path, threads)
    return Animation(*read)


def write_point_cache(path, positions, faces=None, *, format=None, frame_times=None,
                      mesh=None, mesh_format="obj", attributes=None, overwrite=False):
    """Writes the positions (an array or an Animation) as a point cache for Blender or 3ds
    Max: ``format`` 'pc2' or 'mdd', by default from the path's extension. Positions are stored
    as float32 exactly; the connectivity is not: with ``mesh=`` (a path) the base mesh is
    written there too, frame 0 with the faces and ``attributes`` (default: an Animation's
    own) in ``mesh_format`` (obj, ply, ply-ascii, ply-be, off), which read_point_cache(path,
    mesh=...) reads back. MDD stores ``frame_times`` (default: an Animation's own; without
    times frame f is at f / 30 s); PC2 counts frames. All or nothing: the mesh is written
    first and removed again when the cache fails; an existing file is replaced only with
    ``overwrite=True``."""
    frame_times = _frame_times_argument(positions, frame_times)
    attributes = _attributes_argument(positions, attributes)
    positions, faces, _ = _animation_arguments(positions, faces, None)
    positions = positions_array(positions)
    times = frame_times_list(frame_times, positions.shape[0])
    if format is not None and not isinstance(format, str):
        raise TypeError(f"format: expected str, got {type(format).__name__}")
    if not isinstance(mesh_format, str):
        raise TypeError(f"mesh_format: expected str, got {type(mesh_format).__name__}")
    if mesh is None:
        faces = np.empty((0, 3), np.uint32)
        attributes = None
    else:
        faces = faces_array(faces)
        if os.path.abspath(str(mesh)) == os.path.abspath(str(path)):
            raise ValueError(f"mesh: {mesh} would be both the point cache and its base mesh")
    _ddcodec.write_point_cache(str(path), positions, times, format or "", bool(overwrite),
                               "" if mesh is None else str(mesh), faces, attributes,
                               mesh_format)


def write_gltf(path, positions, faces=None, *, fps=None, frame_times=None, attributes=None,
               overwrite=False):
    """Writes the animation (an Animation, or positions and faces) as one binary glTF 2.0
    file (.glb) that three.js, Blender and the Khronos viewer play: frame 0 as the mesh, each
    later frame as a morph target, one weights animation whose key times are ``frame_times``
    (default: an Animation's own; moved to start at 0 when the first is negative), or frame f
    at f / ``fps`` s when fps is given or there are no times (default 30). ``attributes``
    (default: an Animation's own) become texture coordinates, colours, one primitive per group
    and materials (ddcodec/animation_io.h: WriteGltfAnimation). At most 2048 frames
    (InvalidInput beyond; use write_point_cache). All or nothing; an existing file is replaced
    only with ``overwrite=True``."""
    frame_times = _frame_times_argument(positions, frame_times)
    attributes = _attributes_argument(positions, attributes)
    positions, faces, _ = _animation_arguments(positions, faces, None)
    positions = positions_array(positions)
    faces = faces_array(faces)
    if fps is not None and not float(fps) > 0:  # 0 would mean "the frame times" in C++
        raise InvalidInput(f"fps {fps} is not finite and positive")
    times = [] if fps is not None else frame_times_list(frame_times, positions.shape[0])
    _ddcodec.write_gltf(str(path), positions, faces, attributes, times, float(fps or 0),
                        bool(overwrite))


def write_animation(folder, positions, faces=None, *, frame_names=None, attributes=None,
                    format="obj", overwrite=False, threads=0):
    """Writes one mesh file per frame into ``folder`` (format: obj, ply, ply-ascii, ply-be,
    off), named by ``frame_names`` or 0000, 0001, ...; read_animation returns the same
    positions bit for bit. ``attributes`` are written in every file as far as the format
    holds them (ddcodec/animation_io.h: the polygons; OBJ vt, g, usemtl and mtllib; PLY
    texture coordinates and colours), so a folder read_animation read writes back to one that
    reads back with equal attributes. All or nothing: on error no file is left behind. An
    existing non-empty folder is replaced only with ``overwrite=True``.

    ``positions`` may be an Animation (its faces, frame names and attributes are then used).
    """
    attributes = _attributes_argument(positions, attributes)
    positions, faces, frame_names = _animation_arguments(positions, faces, frame_names)
    positions = positions_array(positions)
    faces = faces_array(faces)
    names = frame_names_list(frame_names, positions.shape[0])
    if not isinstance(format, str):
        raise TypeError(f"format: expected str, got {type(format).__name__}")
    _ddcodec.write_animation(str(folder), positions, faces, names, attributes, format,
                             bool(overwrite), threads)


def procedural(kind, frames=60, resolution=0, seed=1):
    """A generated animation (what ``ddgen`` writes): kind 'tube', 'cloth', 'two-component' or
    'sphere'; ``resolution`` 0 is the kind's default. Deterministic for given arguments."""
    positions, faces, names, times = _ddcodec.procedural(kind, frames, resolution, seed)
    return Animation(positions, faces, names, frame_times=times)


def presets():
    """The encoder presets, smallest stream first, as dicts of the fields each sets."""
    return _ddcodec.presets()


def laplacians():
    """The names of the Laplacians a stream can use (``laplacian=`` of encode)."""
    return _ddcodec.laplacian_names()


def _rate_control(targets, rc_fields, encoder_fields, options):
    """RateControlOptions for the target, searching what the caller did not fix (ddenc's
    rule: an option given explicitly is held fixed)."""
    rc = _ddcodec.RateControlOptions()
    if targets:
        ((keyword, value),) = targets.items()
        rc.target = _TARGET_KEYWORDS[keyword]
        rc_fields = {**rc_fields, "value": value}
    rc.search_basis_size = not ({"basis_size", "target_pca_kg"} & encoder_fields.keys())
    rc.search_basis_bits = "basis_bits" not in encoder_fields
    rc.search_anchors = "anchor_count" not in encoder_fields
    metrics = rc_fields.pop("metrics", None)
    assign_fields(rc, rc_fields, "encode")
    if metrics is None:
        metrics = {"threads": options.threads}
    if isinstance(metrics, dict):
        metrics = _metric_options(metrics, "encode: metrics")
    if not isinstance(metrics, _ddcodec.MetricOptions):
        raise TypeError("encode: metrics: expected a dict or a MetricOptions")
    rc.metrics = metrics
    return rc


def encode(positions, faces=None, *, frame_names=None, frame_times=None, attributes=None,
           preset=None, target_bpfv=None, target_kg=None, target_sted=None, **options):
    """Encodes an animation into one .ddm stream, as ddenc does.

    ``positions``: float32/float64 (F, V, 3) or an Animation (then ``faces``,
    ``frame_names``, ``frame_times`` and ``attributes`` default to its own). ``faces``:
    integer (T, 3). ``frame_names``, ``frame_times`` (seconds, one per frame, increasing) and
    ``attributes`` (a dict laid out as empty_attributes(), keys may be left out): stored in
    the stream, returned by decode. Texture coordinates are quantized to ``texcoord_bits``
    (default 12; 0 keeps float32 exactly), colours to ``color_bits`` (default 8); polygons and
    labels are exact. A bad attributes dict raises TypeError / ValueError naming the key, or
    InvalidInput naming the element (an index out of range, a colour outside [0, 1], sizes
    that do not fit the mesh).

    Fixed parameters: ``preset`` ('small', 'balanced' (default) or 'high') fills every preset
    field not given. Rate control: one of ``target_bpfv``, ``target_kg``, ``target_sted`` (or
    ``target=`` and ``value=``) searches the basis size, basis bits, anchor count and step,
    holding fixed those given; a preset cannot be combined with a target.

    Other keywords: the ddc::EncoderOptions and ddc::RateControlOptions fields by their C++
    names (see help(ddcodec)).

    Returns ``(data, stats)``: the stream as bytes and a dict of what the encoder reports
    (total_bytes, total_bpfv, sections, timings, basis_size, anchor_count, kg,
    polygons_triangulated (input polygons that decode as their triangles), ...; with rate
    control also stats['rate_control']: target_met, trials, quality, the options that
    reproduce the stream). Deterministic: the same arguments give the same bytes as ddenc
    with the same options, whatever ``threads``.
    """
    frame_times = _frame_times_argument(positions, frame_times)
    attributes = _attributes_argument(positions, attributes)
    positions, faces, frame_names = _animation_arguments(positions, faces, frame_names)
    positions = positions_array(positions)
    faces = faces_array(faces)
    names = frame_names_list(frame_names, positions.shape[0])
    times = frame_times_list(frame_times, positions.shape[0])
    encoder_fields, rc_fields = split_keywords(options, "encode", _ddcodec.EncoderOptions,
                                               _ddcodec.RateControlOptions)
    given_targets = {k: v for k, v in (("target_bpfv", target_bpfv), ("target_kg", target_kg),
                                       ("target_sted", target_sted)) if v is not None}
    if len(given_targets) + ("target" in rc_fields) > 1:
        raise ValueError("give one target: target_bpfv, target_kg, target_sted or target=")
    if ("target" in rc_fields) != ("value" in rc_fields) and not given_targets:
        raise ValueError("target= and value= go together")
    targeted = bool(given_targets) or "target" in rc_fields
    encoder_options = assign_fields(_ddcodec.EncoderOptions(), encoder_fields, "encode")
    if targeted:
        if preset is not None:
            raise ValueError("preset cannot be combined with a target")
        if {"delta_bits", "delta_step"} & encoder_fields.keys():
            raise ValueError("delta_bits / delta_step cannot be combined with a target: rate "
                             "control chooses the step")
        rate_control = _rate_control(given_targets, rc_fields, encoder_fields, encoder_options)
    else:
        if rc_fields:
            raise ValueError(f"{', '.join(sorted(rc_fields))}: rate control options need a "
                             "target (target_bpfv, target_kg or target_sted)")
        if preset is not None and not isinstance(preset, str):
            raise TypeError(f"preset: expected str, got {type(preset).__name__}")
        encoder_options = _ddcodec.apply_preset(preset or _ddcodec.default_preset,
                                                set(encoder_fields), positions.shape[1],
                                                encoder_options)
        rate_control = None
    return _ddcodec.encode(positions, faces, names, times, attributes, encoder_options,
                           rate_control)


def decode(data, first_frame=0, frame_count=None, *, limits=None):
    """Decodes a .ddm stream (bytes-like) into an Animation (positions float32 (F, V, 3),
    faces int32 (T, 3), frame_names, frame_times, attributes: the stream's, laid out as
    empty_attributes(); with polygons the faces are their fans); only frames
    [first_frame, first_frame + frame_count) when frame_count is given. ``limits``: a DecoderLimits or a dict of its fields.

    Safe on any bytes: a malformed stream raises CorruptStream (TruncatedStream,
    UnsupportedVersion) or LimitExceeded, never crashes.
    """
    data = stream_bytes(data)
    count = _ALL_FRAMES if frame_count is None else frame_count
    positions, faces, names, times, attributes = _ddcodec.decode(data, first_frame, count,
                                                                 _decoder_limits(limits))
    return Animation(positions, faces, names, frame_times=times, attributes=attributes)


class FrameDecoder:
    """A stream decoded up to its model: the sparse solve is done once, then frames are
    synthesized on demand (O(V r) each) without holding the whole animation. For players and
    random access:

        dec = FrameDecoder(data); dec.frame(10); dec.frames(20, 40); dec[-1]; dec[::10]

    Thread-safe: one FrameDecoder may serve several threads.
    """

    def __init__(self, data, *, limits=None):
        self._decoder = _ddcodec.FrameDecoder(stream_bytes(data), _decoder_limits(limits))
        self._faces = None

    @property
    def num_frames(self):
        """F, the number of frames in the stream."""
        return self._decoder.num_frames

    @property
    def num_vertices(self):
        """V, the number of vertices."""
        return self._decoder.num_vertices

    @property
    def faces(self):
        """int32 (T, 3)."""
        if self._faces is None:
            self._faces = self._decoder.faces
        return self._faces

    @property
    def frame_names(self):
        """The names stored by the encoder (one per frame), or an empty list."""
        return self._decoder.frame_names

    @property
    def frame_times(self):
        """The times stored by the encoder (float64 (F,), seconds), or an empty array."""
        return np.asarray(self._decoder.frame_times, dtype=np.float64)

    @property
    def attributes(self):
        """The attributes stored by the encoder, for ``faces`` (a new dict laid out as
        empty_attributes() on each call; empty arrays when the stream has none)."""
        return self._decoder.attributes

    def frame(self, index):
        """Frame ``index`` (negative counts from the end) as float32 (V, 3)."""
        i = frame_index(index, self.num_frames)
        return self._decoder.decode_frames(i, 1)[0]

    def frames(self, start=0, stop=None):
        """Frames [start, stop) as float32 (stop - start, V, 3), Python range rules (negative
        indices count from the end, out-of-range bounds are clipped)."""
        first, last, _ = slice(start, stop).indices(self.num_frames)
        if last <= first:
            return np.empty((0, self.num_vertices, 3), dtype=np.float32)
        return self._decoder.decode_frames(first, last - first)

    def __len__(self):
        return self.num_frames

    def __getitem__(self, key):
        if isinstance(key, slice):
            first, last, step = key.indices(self.num_frames)
            if step == 1:
                return self.frames(first, last)
            return np.stack([self.frame(i) for i in range(first, last, step)]) if range(
                first, last, step) else np.empty((0, self.num_vertices, 3), dtype=np.float32)
        return self.frame(key)

    def __iter__(self):
        for i in range(self.num_frames):
            yield self.frame(i)

    def __repr__(self):
        return f"FrameDecoder({self.num_frames} frames x {self.num_vertices} vertices)"


def compare(original, distorted, faces=None, **options):
    """Errors of ``distorted`` against ``original`` (same vertices, frames and faces), as
    ddcmp reports them: a dict with kg (percent), sted, sted_spatial, sted_temporal, rmse and
    max_error (relative to the original's first-frame bounding-box diagonal), the reference
    sizes, and per-frame series (frame_kg, frame_rmse, ... as float64 arrays).

    ``original`` and ``distorted`` may be Animations; keywords: ``threads`` and the
    ddc::StedOptions fields (spatial_width, temporal_window, dt, c, diameter, ...).
    """
    if isinstance(original, Animation):
        faces = original.faces if faces is None else faces
        original = original.positions
    if isinstance(distorted, Animation):
        distorted = distorted.positions
    a = positions_array(original, "original")
    b = positions_array(distorted, "distorted")
    return _ddcodec.compare(a, b, faces_array(faces), _metric_options(options, "compare"))


def peek(data):
    """The stream header (format_version, vertices, triangles, frames, basis_size, laplacian,
    order: "all", "vertices" or "none", vertex_order_kept) without reading the payload."""
    return _ddcodec.peek(stream_bytes(data))


def inspect(data, *, verify=False, limits=None):
    """What ``ddinfo --json`` prints of a stream, as a dict (less its 'file' key): size and
    bpfv, the header, the encoder options stored (metadata), frame_names, frame_times and
    every chunk's
    offset, bytes and bpfv. Verifies the container's checksums; with ``verify=True`` also
    decodes every frame (adds 'decoded', 'decode_seconds' and, as ddinfo --verify, the counts
    of the stream's 'attributes': polygons, texcoords, color_channels, groups, materials and
    the material_library)."""
    data = stream_bytes(data)
    limits = _decoder_limits(limits)
    report = _ddcodec.inspect(data, limits)
    if verify:
        start = time.monotonic()
        decoder = _ddcodec.FrameDecoder(data, limits)
        block = max(1, min(decoder.num_frames, (1 << 21) // max(1, 3 * decoder.num_vertices)))
        for first in range(0, decoder.num_frames, block):
            decoder.decode_frames(first, min(block, decoder.num_frames - first))
        report["decoded"] = True
        report["decode_seconds"] = time.monotonic() - start
        a = decoder.attributes
        report["attributes"] = {
            "polygons": len(a["polygon_sizes"]), "texcoords": len(a["texcoords"]),
            "color_channels": a["colors"].shape[1], "groups": len(a["group_names"]),
            "materials": len(a["material_names"]), "material_library": a["material_library"]}
    return report

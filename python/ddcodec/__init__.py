# SPDX-License-Identifier: Apache-2.0
"""ddcodec: compression of animated triangle meshes (one connectivity, many frames) with
trajectory PCA and data-dependent discrete Laplacians -- the library behind the ddenc,
dddec, ddinfo and ddcmp tools, on numpy arrays.

Arrays
    positions  float32 or float64 (frames, vertices, 3); C-contiguous float32 is read where
               it is, never copied. Decoded positions are float32 (F, V, 3).
    faces      integer (triangles, 3), 0-based vertex indices; returned as int32.

Reading and writing
    read_animation(path)            a folder with one OBJ/PLY/OFF file per frame (what ddenc
                                    reads), or one mesh file -> Animation
    read_animation("a.glb")         a glTF 2.0 animation (morph targets, skins, Draco)
    read_animation("a.fbx")         FBX, Collada, ... through Assimp (if has_assimp)
    read_animation(cache, mesh=m)   a PC2/MDD point cache with its base mesh
    write_animation(folder, anim)   one file per frame (OBJ, PLY, OFF), all or nothing
    write_point_cache(path, anim)   a PC2/MDD point cache (Blender, 3ds Max); mesh=base.obj
                                    also writes its base mesh
    write_gltf(path, anim)          a .glb with the frames as morph targets (web viewers),
                                    at the animation's frame_times (or fps=N)
    procedural(kind, frames=60)     generated animations: tube, cloth, two-component, sphere
                                    (what ddgen writes)

Attributes
    anim.attributes                 what the mesh carries besides positions, the same in every
                                    frame: polygons, texture coordinates per corner, vertex
                                    colours, group and material labels and names, the material
                                    library (layout: empty_attributes()). Readers fill it,
                                    encode stores it, decode returns it, writers write it (or
                                    give attributes= a dict to any of them).

Encoding (ddenc)
    data, stats = encode(positions, faces)          preset 'balanced'
    encode(anim, preset='small', laplacian='mv-average')
    encode(anim, target_bpfv=1.0)                   rate control: least KG at that rate
    encode(anim, target_kg=0.5)                     least rate at that KG (also target_sted)
    encode(anim, basis_size=55, basis_bits=14, delta_step=0.002)
  Keywords: every ddc::EncoderOptions field (laplacian, basis_size, target_pca_kg,
  basis_bits, delta_step, delta_bits, anchor_count, weight_bits, dd_ridge,
  average_frame_bits, keep_order, texcoord_bits, color_bits, threads) and every ddc::RateControlOptions field
  (target + value, or target_bpfv / target_kg / target_sted; tolerance, minimize, effort,
  search_basis_size, search_basis_bits, search_anchors, max_trials, metrics). A preset fills
  the fields not given; with a target, rate control searches the basis size, basis bits,
  anchor count and step, holding those given fixed. The same request gives the same bytes as
  ddenc.

Decoding (dddec)
    anim = decode(data)             all frames; positions, faces = decode(data) also works
    dec = FrameDecoder(data)        solve once, then dec.frame(10), dec.frames(20, 40), dec[5:9]

Measuring (ddcmp, ddinfo)
    compare(original, decoded, faces)  {'kg', 'sted', 'rmse', 'max_error', ...}
    inspect(data)                      what `ddinfo --json` prints, as a dict
    peek(data)                         the stream header only

Errors are ddcodec.Error subclasses: InvalidInput (also a ValueError), IoError (an OSError),
CorruptStream (TruncatedStream, UnsupportedVersion), LimitExceeded (ResourceExhausted),
NumericalFailure, InternalError; each has .code (StatusCode) and .message. Wrong shapes or
dtypes raise ValueError or TypeError naming the argument.

Every function is thread-safe and releases the GIL while the library works; the arrays given
must not be modified until the call returns.
"""

from ._errors import (CorruptStream, Error, InternalError, InvalidInput, IoError,
                      LimitExceeded, NumericalFailure, ResourceExhausted, StatusCode,
                      TruncatedStream, UnsupportedVersion)
from ._api import (Animation, FrameDecoder, compare, decode, empty_attributes, encode, inspect,
                   laplacians, peek, presets, procedural, read_animation, write_animation,
                   write_gltf, write_point_cache)
from ._ddcodec import (DecoderLimits, EncoderOptions, MetricOptions, RateControlOptions,
                       StedOptions, __version__, has_assimp, mesh_formats, procedural_kinds)

__all__ = [
    "Animation", "FrameDecoder", "compare", "decode", "empty_attributes", "encode", "inspect", "laplacians", "peek",
    "presets", "procedural", "read_animation", "write_animation", "write_gltf",
    "write_point_cache",
    "DecoderLimits",
    "EncoderOptions", "MetricOptions", "RateControlOptions", "StedOptions", "has_assimp", "mesh_formats",
    "procedural_kinds", "Error", "InvalidInput", "IoError", "CorruptStream", "TruncatedStream",
    "UnsupportedVersion", "LimitExceeded", "ResourceExhausted", "NumericalFailure",
    "InternalError", "StatusCode", "__version__",
]

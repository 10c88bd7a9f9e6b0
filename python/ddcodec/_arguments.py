# SPDX-License-Identifier: Apache-2.0
"""Checks and conversions of the arguments users pass: arrays to the exact dtype and layout
the extension views in place, keyword options onto the C++ option structs. Errors name the
argument and what was expected (TypeError for a wrong type or dtype, ValueError for a wrong
shape or value)."""

import math
import numbers

import numpy as np

from ._errors import InvalidInput

_UINT32_MAX = 2**32 - 1


def positions_array(value, name="positions"):
    """float32 C-contiguous (F, V, 3): the caller's array itself when it already is one."""
    array = np.asarray(value)
    if array.dtype not in (np.float32, np.float64):
        raise TypeError(f"{name}: expected float32 or float64 values, got {array.dtype}")
    if array.ndim != 3 or array.shape[2] != 3:
        raise ValueError(f"{name}: expected shape (frames, vertices, 3), got {array.shape}")
    if array.shape[0] == 0 or array.shape[1] == 0:
        raise ValueError(f"{name}: expected at least one frame and one vertex, got "
                         f"{array.shape}")
    return np.ascontiguousarray(array, dtype=np.float32)


def _index_values(array, name):
    """Checks that an integer array's values are 0-based uint32 indices (naming the row)."""
    if array.dtype.kind not in "iu":
        raise TypeError(f"{name}: expected integer indices, got {array.dtype}")
    if array.size:
        low, high = int(array.min()), int(array.max())
        if low < 0:
            row = int(np.argwhere(array < 0)[0][0])
            raise ValueError(f"{name}: index {low} in row {row} is negative (indices are "
                             "0-based)")
        if high > _UINT32_MAX:
            raise ValueError(f"{name}: index {high} does not fit 32 bits")


def faces_array(value, name="faces"):
    """uint32 C-contiguous (T, 3) from any integer array-like of non-negative indices."""
    if value is None:
        raise TypeError(f"{name}: required (an integer array of shape (triangles, 3))")
    array = np.asarray(value)
    if array.dtype.kind not in "iu":
        raise TypeError(f"{name}: expected integer vertex indices, got {array.dtype}")
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"{name}: expected shape (triangles, 3), got {array.shape}")
    _index_values(array, name)
    if array.dtype == np.int32 and array.flags.c_contiguous:
        return array.view(np.uint32)  # the same bits: every index is non-negative
    return np.ascontiguousarray(array, dtype=np.uint32)


# The keys of an attributes dict (ddc::MeshAttributes' fields): index arrays and their
# columns (0: one dimension), value arrays and theirs (None: 3 or 4 channels), name lists.
_ATTRIBUTE_INDICES = {"polygon_sizes": 0, "texcoord_indices": 3, "face_groups": 0,
                      "face_materials": 0}
_ATTRIBUTE_VALUES = {"texcoords": 2, "colors": None}
_ATTRIBUTE_NAMES = ("group_names", "material_names")
ATTRIBUTE_KEYS = ("polygon_sizes", "texcoords", "texcoord_indices", "colors", "face_groups",
                  "group_names", "face_materials", "material_names", "material_library")


def _attribute_array(array, name, columns):
    """`array` of shape (n,) (columns 0), (n, columns) or (n, 3 | 4) (columns None)."""
    if array.size == 0:
        return
    if columns == 0:
        ok, expected = array.ndim == 1, "(n,)"
    elif columns is None:
        ok, expected = array.ndim == 2 and array.shape[1] in (3, 4), "(vertices, 3 or 4)"
    else:
        ok, expected = array.ndim == 2 and array.shape[1] == columns, f"(n, {columns})"
    if not ok:
        raise ValueError(f"{name}: expected shape {expected}, got {array.shape}")


def attributes_dict(value, name="attributes"):
    """An attributes dict (keys ATTRIBUTE_KEYS, any may be missing) with uint32 / float32
    C-contiguous arrays, lists of str and a str; None stays None (no attributes). Kinds, shapes
    and signs are checked here, naming the key; the rest of the contract (sizes against the
    mesh, indices in range, colours in [0, 1], names without control bytes) by the library,
    whose InvalidInput names the element."""
    if value is None:
        return None
    if not isinstance(value, dict):
        raise TypeError(f"{name}: expected a dict (keys {', '.join(ATTRIBUTE_KEYS)}), got "
                        f"{type(value).__name__}")
    unknown = sorted(set(value) - set(ATTRIBUTE_KEYS))
    if unknown:
        raise ValueError(f"{name}: unknown key {unknown[0]!r} (valid: "
                         f"{', '.join(ATTRIBUTE_KEYS)})")
    checked = {}
    for key, item in value.items():
        where = f"{name}: {key}"
        if item is None:
            continue
        if key in _ATTRIBUTE_INDICES:
            array = np.asarray(item)
            if array.size == 0:
                array = array.astype(np.uint32)
            _index_values(array, where)
            _attribute_array(array, where, _ATTRIBUTE_INDICES[key])
            checked[key] = np.ascontiguousarray(array, dtype=np.uint32)
        elif key in _ATTRIBUTE_VALUES:
            array = np.asarray(item)
            if array.size and array.dtype.kind not in "fiu":
                raise TypeError(f"{where}: expected numbers, got {array.dtype}")
            _attribute_array(array, where, _ATTRIBUTE_VALUES[key])
            checked[key] = np.ascontiguousarray(array, dtype=np.float32)
        elif key in _ATTRIBUTE_NAMES:
            if isinstance(item, str):
                raise TypeError(f"{where}: expected a list of str, got one str")
            names = list(item)
            for i, n in enumerate(names):
                if not isinstance(n, str):
                    raise TypeError(f"{where}[{i}]: expected str, got {type(n).__name__}")
            checked[key] = names
        elif not isinstance(item, str):
            raise TypeError(f"{where}: expected str, got {type(item).__name__}")
        else:
            checked[key] = item
    return checked


def frame_names_list(value, num_frames):
    """A list of num_frames strings, or [] for none."""
    if value is None:
        return []
    names = list(value)
    if names and len(names) != num_frames:
        raise ValueError(f"frame_names: expected {num_frames} names (one per frame), got "
                         f"{len(names)}")
    for i, name in enumerate(names):
        if not isinstance(name, str):
            raise TypeError(f"frame_names[{i}]: expected str, got {type(name).__name__}")
    return names


def frame_times_list(value, num_frames):
    """A list of num_frames finite, increasing float seconds, or [] for none (the C++ side
    checks finiteness and order and names the frame)."""
    if value is None:
        return []
    times = [float(t) for t in np.asarray(value, dtype=np.float64).reshape(-1)]
    if times and len(times) != num_frames:
        raise ValueError(f"frame_times: expected {num_frames} times (one per frame), got "
                         f"{len(times)}")
    return times


def stream_bytes(data, name="data"):
    """The stream as an immutable bytes object (copied when given as another buffer)."""
    if isinstance(data, bytes):
        return data
    if isinstance(data, (bytearray, memoryview)):
        return bytes(data)
    if isinstance(data, np.ndarray):
        if data.dtype != np.uint8:
            raise TypeError(f"{name}: expected bytes or a uint8 array, got a {data.dtype} array")
        return data.tobytes()
    raise TypeError(f"{name}: expected bytes, bytearray, memoryview or a uint8 array, got "
                    f"{type(data).__name__}")


def frame_index(index, num_frames, name="frame"):
    """A Python index (negative counts from the end) as 0..num_frames-1."""
    if isinstance(index, bool) or not isinstance(index, numbers.Integral):
        raise TypeError(f"{name}: expected an integer, got {type(index).__name__}")
    i = int(index)
    if i < 0:
        i += num_frames
    if not 0 <= i < num_frames:
        raise IndexError(f"{name} {int(index)} out of range for {num_frames} frames")
    return i


def _checked_value(owner, field, value, current):
    """`value` fit for `field`, whose current value `current` tells its C++ type."""
    where = f"{owner}: {field}"
    if isinstance(current, bool):
        if not isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{where}: expected bool, got {type(value).__name__}")
        return bool(value)
    if isinstance(current, numbers.Integral):
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
            raise TypeError(f"{where}: expected an integer, got {type(value).__name__}")
        if int(value) < 0:
            raise ValueError(f"{where}: expected a non-negative integer, got {int(value)}")
        return int(value)
    if isinstance(current, float):
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
            raise TypeError(f"{where}: expected a number, got {type(value).__name__}")
        if not math.isfinite(float(value)):
            raise ValueError(f"{where}: expected a finite number, got {value}")
        return float(value)
    if isinstance(current, str):
        if not isinstance(value, str):
            raise TypeError(f"{where}: expected str, got {type(value).__name__}")
        return value
    return value  # a nested options struct: the caller converts it


def assign_fields(target, values, owner):
    """Sets each named field of the C++ options struct `target`; returns `target`."""
    for field, value in values.items():
        current = getattr(target, field)
        checked = _checked_value(owner, field, value, current)
        try:
            setattr(target, field, checked)
        except TypeError as e:  # e.g. an integer beyond the field's 32 bits
            raise ValueError(f"{owner}: {field}: {value!r} is out of range ({e})") from None
        except InvalidInput as e:  # a name the library does not know (laplacian, target)
            raise InvalidInput(f"{owner}: {field}: {e.message}") from None
    return target


def split_keywords(keywords, owner, *structs):
    """Splits keyword arguments among option structs by their field names (`_fields`);
    unknown names are a TypeError listing the valid ones."""
    parts = [{} for _ in structs]
    for key, value in keywords.items():
        for part, struct in zip(parts, structs):
            if key in struct._fields:
                part[key] = value
                break
        else:
            valid = sorted({f for s in structs for f in s._fields})
            raise TypeError(f"{owner}() got an unexpected keyword argument '{key}' (valid: "
                            f"{', '.join(valid)})")
    return parts

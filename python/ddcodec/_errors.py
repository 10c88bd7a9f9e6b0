# SPDX-License-Identifier: Apache-2.0
"""The exceptions of ddcodec: one class per family of the C++ library's ddc::StatusCode.

Every error of the library is a ``ddcodec.Error``; its subclass tells the family, ``code``
the exact ``StatusCode`` and ``message`` the library's message (which names the file, the
frame, the field or the chunk concerned). Families that have a natural built-in counterpart
also derive from it, so ``except ValueError`` or ``except OSError`` work as usual.
"""

import enum


class StatusCode(enum.IntEnum):
    """ddc::StatusCode (ddcodec/status.h): stable values, append only."""

    OK = 0
    INVALID_ARGUMENT = 1
    TRUNCATED = 2
    CORRUPT_DATA = 3
    UNSUPPORTED_VERSION = 4
    LIMIT_EXCEEDED = 5
    NUMERICAL_FAILURE = 6
    RESOURCE_EXHAUSTED = 7
    INTERNAL = 8
    IO_ERROR = 9


class Error(Exception):
    """Base class of every ddcodec error. Attributes: ``code`` (StatusCode), ``message``."""

    code = StatusCode.INTERNAL

    def __init__(self, message, code=None):
        super().__init__(message)
        self.message = message
        if code is not None:
            self.code = StatusCode(code)

    def __str__(self):
        return f"{self.code.name}: {self.message}"


class InvalidInput(Error, ValueError):
    """The input is malformed or breaks a documented rule (INVALID_ARGUMENT): a bad
    animation (NaN coordinate, index out of range, mismatched frames), options out of range."""

    code = StatusCode.INVALID_ARGUMENT


class IoError(Error, OSError):
    """A file or folder could not be opened, read or written (IO_ERROR)."""

    code = StatusCode.IO_ERROR


class CorruptStream(Error, ValueError):
    """The bytes are not a valid .ddm stream (CORRUPT_DATA), or a subclass's case."""

    code = StatusCode.CORRUPT_DATA


class TruncatedStream(CorruptStream):
    """The stream ended early (TRUNCATED): more bytes could help."""

    code = StatusCode.TRUNCATED


class UnsupportedVersion(CorruptStream):
    """The stream comes from a newer or unknown format version (UNSUPPORTED_VERSION)."""

    code = StatusCode.UNSUPPORTED_VERSION


class LimitExceeded(Error):
    """The stream asks for more than the DecoderLimits allow (LIMIT_EXCEEDED); raise the
    limits (``limits=`` of decode, FrameDecoder, inspect) for huge assets."""

    code = StatusCode.LIMIT_EXCEEDED


class ResourceExhausted(LimitExceeded, MemoryError):
    """The machine's memory ran out (RESOURCE_EXHAUSTED)."""

    code = StatusCode.RESOURCE_EXHAUSTED


class NumericalFailure(Error, ArithmeticError):
    """A fit or a sparse factorization failed (NUMERICAL_FAILURE), e.g. a degenerate mesh."""

    code = StatusCode.NUMERICAL_FAILURE


class InternalError(Error, RuntimeError):
    """An invariant of the library failed (INTERNAL): a bug, please report it."""

    code = StatusCode.INTERNAL


_CLASS_OF_CODE = {
    cls.code: cls
    for cls in (InvalidInput, IoError, CorruptStream, TruncatedStream, UnsupportedVersion,
                LimitExceeded, ResourceExhausted, NumericalFailure, InternalError)
}


def error_from_status(code, message):
    """The exception for a ddc::Status (called by the extension when a call fails)."""
    try:
        status = StatusCode(code)
    except ValueError:
        return InternalError(f"unknown status code {code}: {message}")
    return _CLASS_OF_CODE.get(status, InternalError)(message, status)

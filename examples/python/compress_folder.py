#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Compresses a folder of mesh frames (one OBJ/PLY/OFF file per frame) into a .ddm stream at a
target rate, decodes it again and prints the errors: the ddenc + dddec + ddcmp round trip
in a few lines of Python. Copy it and adapt it.

    python3 compress_folder.py FRAMES_DIR OUT.ddm [--bpfv 1.0] [--decoded-dir DIR]
"""

import argparse
import sys
import time

import ddcodec


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("frames", help="folder with one mesh file per frame")
    parser.add_argument("output", help="the .ddm file to write")
    parser.add_argument("--bpfv", type=float, default=1.0, help="target bits per frame and vertex")
    parser.add_argument("--decoded-dir", help="also write the decoded frames here (OBJ)")
    args = parser.parse_args()

    try:
        animation = ddcodec.read_animation(args.frames)
        start = time.monotonic()
        data, stats = ddcodec.encode(animation, target_bpfv=args.bpfv)
        encode_seconds = time.monotonic() - start
        with open(args.output, "wb") as out:
            out.write(data)

        start = time.monotonic()
        decoded = ddcodec.decode(data)
        decode_seconds = time.monotonic() - start
        errors = ddcodec.compare(animation, decoded)
        if args.decoded_dir:
            ddcodec.write_animation(args.decoded_dir, decoded, overwrite=True)
    except ddcodec.Error as e:
        print(f"compress_folder: {e}", file=sys.stderr)
        return 2

    raw_bytes = animation.positions.nbytes
    print(f"{animation.num_frames} frames x {animation.num_vertices} vertices: "
          f"{len(data)} bytes ({stats['total_bpfv']:.3f} bpfv, {raw_bytes / len(data):.1f}x "
          f"smaller than float32), encoded in {encode_seconds:.2f} s, decoded in "
          f"{decode_seconds:.2f} s")
    print(f"KG {errors['kg']:.4f} %, STED {errors['sted']:.5f}, max error "
          f"{errors['max_error']:.2e} of the bounding-box diagonal")
    return 0


if __name__ == "__main__":
    sys.exit(main())

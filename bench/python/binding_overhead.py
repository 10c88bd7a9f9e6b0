#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""What the Python module costs over the C++ tools on the same data, in one run: encode and
decode wall time of ddcodec (numpy in, numpy out) against ddenc's and dddec's own timings
(--json), and the bytes (must be identical).

    PYTHONPATH=build/python /usr/bin/python3 bench/python/binding_overhead.py \
        --apps build/apps FRAMES_DIR [FRAMES_DIR ...] [--repeats 3] [--threads 1]

Prints one Markdown table row per sequence: best of --repeats for each side.
"""

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import ddcodec


def best_of(repeats, call):
    best, result = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        result = call()
        best = min(best, time.perf_counter() - start)
    return best, result


def tool_json(apps, tool, *args):
    done = subprocess.run([str(Path(apps) / tool), *map(str, args), "--json"],
                          capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("frames", nargs="+", help="folders of mesh frames")
    parser.add_argument("--apps", required=True, help="folder with ddenc and dddec")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()

    print("| sequence | V x F | ddenc encode s | ddcodec.encode s | ratio | dddec s (process) "
          "| ddcodec.decode s | ratio | same bytes |")
    print("|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as scratch:
        for folder in args.frames:
            anim = ddcodec.read_animation(folder)
            stream = Path(scratch) / "tool.ddm"
            tool_encode = float("inf")
            for _ in range(args.repeats):
                report = tool_json(args.apps, "ddenc", folder, "-o", stream, "--force",
                                   "--threads", args.threads)
                tool_encode = min(tool_encode, report["timings"]["encode"])
            py_encode, (data, _) = best_of(
                args.repeats, lambda: ddcodec.encode(anim, threads=args.threads))
            decoded_dir = Path(scratch) / "decoded"
            # dddec's whole process (parse, decode, write OBJ) against decode to arrays: the
            # work a Python user skips (text output) is part of the tool's figure.
            tool_decode, _ = best_of(args.repeats, lambda: subprocess.run(
                [str(Path(args.apps) / "dddec"), str(stream), "-o", str(decoded_dir), "--force",
                 "--quiet"], check=True))
            py_decode, _ = best_of(args.repeats, lambda: ddcodec.decode(data))
            same = data == stream.read_bytes()
            print(f"| {Path(folder).name} | {anim.num_vertices} x {anim.num_frames} | "
                  f"{tool_encode:.3f} | {py_encode:.3f} | {py_encode / tool_encode:.2f} | "
                  f"{tool_decode:.3f} | {py_decode:.3f} | {py_decode / tool_decode:.2f} | "
                  f"{'yes' if same else 'NO'} |")
            sys.stdout.flush()


if __name__ == "__main__":
    main()

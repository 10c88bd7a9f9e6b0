#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""How encode and decode grow with the mesh (issue 18): ddgen cloths of about 10k, 50k and 250k
vertices at 60 frames (10k also at 600 frames; 1M with --big, about 4 GB of PLY), each encoded
with ddenc's defaults and decoded with dddec, against Draco per frame and quant+zstd on the same
folders. Prints a Markdown table (time, peak RSS, bpfv, KG) and the growth exponents of encode
and decode time in V (least squares of log time on log V over the 60-frame rows).

  /usr/bin/python3 bench/scale/scale.py [--build build] [--work /tmp/ddc-scale] [--big]

Needs a Release build with -DDDC_BUILD_BENCH=ON (ddgen, ddenc, dddec, bench/baselines/
draco_frames and quantize_zstd). Generated folders go to --work and are deleted after use.
"""

import argparse
import datetime
import json
import math
import os
import platform
import shutil
import subprocess
import sys

# Cloth resolution n gives (n + 1)^2 vertices.
SIZES = [(99, 60), (99, 600), (223, 60), (499, 60)]
BIG_SIZES = [(999, 60)]


def run_timed(command):
    """Runs command under /usr/bin/time; returns (stdout, wall seconds, peak RSS in KiB)."""
    timed = ["/usr/bin/time", "-f", "TIME %e %M"] + command
    done = subprocess.run(timed, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"scale: {' '.join(command)} failed ({done.returncode}):\n{done.stderr}")
    last = [line for line in done.stderr.splitlines() if line.startswith("TIME ")][-1]
    _, wall, rss = last.split()
    return done.stdout, float(wall), int(rss)


def last_json(text):
    return json.loads([line for line in text.splitlines() if line.startswith("{")][-1])


def measure(args, resolution, frames):
    folder = os.path.join(args.work, f"cloth-{resolution}-{frames}")
    stream = folder + ".ddm"
    decoded = folder + "-decoded.pc2"
    subprocess.run([os.path.join(args.build, "apps/ddgen"), folder, "--kind", "cloth",
                    "--resolution", str(resolution), "--frames", str(frames), "--format", "ply",
                    "--force"], check=True, stdout=subprocess.DEVNULL)
    row = {"resolution": resolution, "frames": frames}
    try:
        out, wall, rss = run_timed([os.path.join(args.build, "apps/ddenc"), folder, "-o", stream,
                                    "--force", "--json"])
        summary = json.loads(out)
        row.update(vertices=summary["vertices"], enc_wall=wall, enc_rss=rss,
                   enc_lib=summary["timings"]["encode"], bpfv=summary["bpfv"],
                   kg=summary["decoder_kg"])
        row["float_kb"] = summary["vertices"] * frames * 3 * 4 / 1024
        _, wall, rss = run_timed([os.path.join(args.build, "apps/dddec"), stream, "-o", decoded,
                                  "--force", "-q"])
        row.update(dec_wall=wall, dec_rss=rss)
        for name, tool in (("draco", ["bench/baselines/draco_frames", "--qp", str(args.draco_qp)]),
                           ("zstd", ["bench/baselines/quantize_zstd", "--bits",
                                     str(args.zstd_bits)])):
            out, _, _ = run_timed([os.path.join(args.build, tool[0]), folder] + tool[1:])
            result = last_json(out)
            row[name] = {key: result[key] for key in ("bpfv", "kg", "encode_s", "decode_s",
                                                      "rss_peak_kb")}
    finally:
        shutil.rmtree(folder, ignore_errors=True)
        for path in (stream, decoded, os.path.splitext(decoded)[0] + ".obj"):
            if os.path.exists(path):
                os.remove(path)
    return row


def growth_exponent(rows, key):
    """Slope of log(time) against log(V), least squares (nan below two distinct sizes)."""
    points = [(math.log(r["vertices"]), math.log(r[key])) for r in rows if r[key] > 0]
    if len(points) < 2:
        return float("nan")
    mx = sum(x for x, _ in points) / len(points)
    my = sum(y for _, y in points) / len(points)
    sxx = sum((x - mx) ** 2 for x, _ in points)
    if sxx == 0:
        return float("nan")
    return sum((x - mx) * (y - my) for x, y in points) / sxx


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default="build", help="Release build folder")
    parser.add_argument("--work", default="/tmp/ddc-scale", help="scratch folder for the data")
    parser.add_argument("--big", action="store_true", help="also the 1M-vertex cloth (~4 GB)")
    parser.add_argument("--draco-qp", type=int, default=11)
    parser.add_argument("--zstd-bits", type=int, default=12)
    parser.add_argument("--sizes", help="RESOLUTIONxFRAMES,... in place of the default sizes "
                        "(a quick check of the script: --sizes 20x10,40x10)")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    sizes = SIZES + (BIG_SIZES if args.big else [])
    if args.sizes:
        sizes = [tuple(int(n) for n in size.split("x")) for size in args.sizes.split(",")]
    rows = []
    for resolution, frames in sizes:
        print(f"scale: cloth {resolution} x {frames} frames", file=sys.stderr, flush=True)
        rows.append(measure(args, resolution, frames))

    print(f"{datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, {platform.node()}, "
          f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the end\n")
    print("| V | F | float32 MB | ddenc s (library encode) | ddenc RSS MB (x float32) | "
          "dddec s | dddec RSS MB | bpfv | KG % | "
          f"Draco qp {args.draco_qp}: enc / dec s, bpfv, KG % | "
          f"quant+zstd {args.zstd_bits} bits: enc / dec s, bpfv, KG % |")
    print("|" + "---|" * 11)
    for r in rows:
        mb = r["float_kb"] / 1024
        d, z = r["draco"], r["zstd"]
        print(f"| {r['vertices']} | {r['frames']} | {mb:.1f} | {r['enc_wall']:.1f} "
              f"({r['enc_lib']:.1f}) | {r['enc_rss'] / 1024:.0f} ({r['enc_rss'] / r['float_kb']:.2f}) "
              f"| {r['dec_wall']:.1f} | {r['dec_rss'] / 1024:.0f} | {r['bpfv']:.3f} "
              f"| {r['kg']:.3f} | {d['encode_s']:.1f} / {d['decode_s']:.1f}, {d['bpfv']:.2f}, "
              f"{d['kg']:.3f} | {z['encode_s']:.1f} / {z['decode_s']:.1f}, {z['bpfv']:.2f}, "
              f"{z['kg']:.3f} |")
    base_frames = rows[0]["frames"]
    at60 = [r for r in rows if r["frames"] == base_frames]
    for r in rows:
        r["draco_enc"], r["draco_dec"] = r["draco"]["encode_s"], r["draco"]["decode_s"]
    print(f"\nGrowth in V at {base_frames} frames (time ~ V^k, least squares on log-log): "
          f"ddenc k = {growth_exponent(at60, 'enc_wall'):.2f} "
          f"(library encode {growth_exponent(at60, 'enc_lib'):.2f}), "
          f"dddec k = {growth_exponent(at60, 'dec_wall'):.2f}; "
          f"Draco encode {growth_exponent(at60, 'draco_enc'):.2f}, "
          f"decode {growth_exponent(at60, 'draco_dec'):.2f}.")


if __name__ == "__main__":
    main()

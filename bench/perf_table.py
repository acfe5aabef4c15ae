#!/usr/bin/env python3
"""Makes README's performance table from the JSON files of scripts/bench.sh.

    perf_table.py RESULTS_DIR [README.md]

RESULTS_DIR holds vertex.json, setup.json, fill.json, frames.json and
vs_llvmpipe.threads<N>.json (Google Benchmark --benchmark_out files). The
table replaces what lies between the markers <!-- perf-table:begin --> and
<!-- perf-table:end --> of README.md; nothing else in the file changes.
Without README.md the table is only printed.
"""
import datetime
import glob
import json
import os
import re
import subprocess
import sys

BEGIN, END = "<!-- perf-table:begin -->", "<!-- perf-table:end -->"
ISAS = [("scalar", "scalar"), ("sse4", "SSE4.1"), ("avx2", "AVX2"), ("avx512", "AVX-512")]
VERTEX_CONFIGS = [("unlit", "unlit"), ("directional_diffuse", "1 directional, diffuse"),
                  ("3_lights_specular_point_spot", "3 lights: specular, point, spot"),
                  ("8_lights", "8 lights (directional, point, spot; specular)")]
SCENES = [("bench_vertex_bound.json", "vertex-bound"), ("bench_fill_bound.json", "fill-bound"),
          ("bench_real_mesh.json", "real meshes")]


LOADS = []  # 1-minute load averages at the start of each program (Google Benchmark's context)


def load(path):
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        data = json.load(f)
    LOADS.extend(data.get("context", {}).get("load_avg", [])[:1])
    out = {}
    for b in data.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration" or b.get("error_occurred"):
            continue
        out[b.get("run_name", b["name"])] = b
    return out


def by_prefix(results, prefix):
    for name, b in results.items():
        if name.startswith(prefix):
            return b
    return None


def ms(b):
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
    return b["real_time"] * scale


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


def git_commit(root):
    try:
        return subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return lines


def make(results_dir, root):
    vertex = load(os.path.join(results_dir, "vertex.json"))
    setup = load(os.path.join(results_dir, "setup.json"))
    fill = load(os.path.join(results_dir, "fill.json"))
    frames = load(os.path.join(results_dir, "frames.json"))
    vs = {}
    for path in sorted(glob.glob(os.path.join(results_dir, "vs_llvmpipe.threads*.json"))):
        vs[int(re.search(r"threads(\d+)", path).group(1))] = load(path)
    renderer = ""
    for res in vs.values():
        for b in res.values():
            if b.get("label", "").startswith("llvmpipe"):
                renderer = b["label"]
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    out = [f"Measured by `scripts/bench.sh` on {now}, commit `{git_commit(root)}`: {cpu_model()}, "
           f"{os.cpu_count()} cores; Mesa {renderer or 'llvmpipe'} through OSMesa. "
           "Each ratio comes from one process that timed both renderers."]
    if LOADS:
        out[-1] += (f" Load average when the programs started: {min(LOADS):.1f} to {max(LOADS):.1f} "
                    f"on {os.cpu_count()} cores (other work on the machine takes cores from the "
                    "2-thread runs).")
    out.append("")

    out += ["**Frames, tessera vs llvmpipe** (1920x1080, median ms per frame of frames drawn alternately "
            "by both, same thread count: tessera `DeviceOptions::threads`, llvmpipe `LP_NUM_THREADS`; "
            "ratio = llvmpipe / tessera, above 1 means tessera is faster)", ""]
    rows = []
    for key, title in SCENES:
        for t in sorted(vs):
            b = by_prefix(vs[t], f"vs_llvmpipe/{key}/threads:{t}")
            if not b:
                continue
            rows.append([f"{title} (`{key}`)", str(t), f"{b['tessera_ms']:.1f}", f"{b['llvmpipe_ms']:.1f}",
                         f"**{b['ratio']:.2f}**", f"{b.get('diff_over_8', 0) * 100:.2f}%"])
    out += table(["scene", "threads", "tessera ms", "llvmpipe ms", "ratio", "pixels differing > 8/255"], rows)

    out += ["", "**Vertex shading**, one thread, M vertices per CPU second (speed-up over scalar), "
            "specialized variants; 16384 vertices in blocks of 1024", ""]
    rows = []
    for key, title in VERTEX_CONFIGS:
        base = by_prefix(vertex, f"vertex/{key}/scalar/specialized")
        row = [title]
        for isa, _ in ISAS:
            b = by_prefix(vertex, f"vertex/{key}/{isa}/specialized")
            if not b:
                row.append("n/a")
                continue
            v = b["items_per_second"] / 1e6
            row.append(f"{v:.1f}" + (f" ({b['items_per_second'] / base['items_per_second']:.1f}x)" if base else ""))
        b = by_prefix(vertex, f"vertex/{key}/scalar/specialized")
        row.append(f"`{b.get('label', '')}`" if b else "")
        rows.append(row)
    out += table(["lighting"] + [n for _, n in ISAS] + ["variant"], rows)

    out += ["", "**Specialization**: vertex kernels with a specialized variant vs `force_generic` (one "
            "thread, M vertices/s), and whole frames of the standard scenes lit by one directional "
            "diffuse light with `DeviceOptions::generic_kernels` off and on (median ms per frame, frames "
            "alternating; generic raster kernels have no constant-color path and read the depth, blend and shading "
            "state per pixel, which the fill-bound frame pays; vertex shading is a small share of the vertex-bound and "
            "real-mesh frames, which barely move)", ""]
    rows = []
    for key, title in VERTEX_CONFIGS:
        for isa, isa_name in ISAS:
            sp = by_prefix(vertex, f"vertex/{key}/{isa}/specialized")
            g = by_prefix(vertex, f"vertex/{key}/{isa}/generic")
            if sp and g and sp.get("label") != g.get("label"):
                rows.append([f"vertex kernel, {title}, {isa_name} (`{sp.get('label', '')}`)",
                             f"{sp['items_per_second'] / 1e6:.1f} M/s", f"{g['items_per_second'] / 1e6:.1f} M/s",
                             f"{sp['items_per_second'] / g['items_per_second']:.2f}x"])
    for scene, scene_title in [("bench_vertex_bound.json", "vertex-bound"), ("bench_fill_bound.json", "fill-bound"),
                               ("bench_real_mesh.json", "real-mesh")]:
        for t in (1, 2):
            b = by_prefix(frames, f"specialization/{scene}/threads:{t}")
            if b:
                rows.append([f"frame, {scene_title} scene, 1 directional diffuse light, {t} thread{'s' if t > 1 else ''}",
                             f"{b['specialized_ms']:.1f} ms", f"{b['generic_ms']:.1f} ms", f"{b['speedup']:.2f}x"])
    out += table(["what", "specialized", "generic", "speed-up"], rows)

    out += ["", "**Triangle setup + binning**, one thread, per CPU second (internal `FrameBins`, chunks of "
            "2048 triangles, no rasterization)", ""]
    rows = []
    for key, title in [("grid_4px", "4x4-pixel grid cells, trivially accepted"),
                       ("grid_16px", "16x16-pixel grid cells"),
                       ("clip_near", "clip-heavy: every triangle crosses the near plane"),
                       ("clip_guard", "clip-heavy: every triangle leaves the guard band")]:
        b = by_prefix(setup, f"setup/{key}")
        if b:
            rows.append([title, f"{b['triangles']:.0f}", f"{b['items_per_second'] / 1e6:.2f}"])
    out += table(["case", "triangles", "M triangles/s"], rows)

    out += ["", "**Fill rate** (public API, 1920x1080, unlit smooth colors, M pixels/s; M triangles/s for "
            "small triangles; textured: a 256x256 RGBA texture, modulate)", ""]
    rows = []
    for key, title in [("large_opaque", "12 full-screen layers, depth test"),
                       ("large_blend", "12 full-screen layers, alpha blend"),
                       ("small_2px", "2-pixel triangles (2x2 grid cells)"),
                       ("small_8px", "8-pixel triangles (4x4 grid cells)"),
                       ("large_bilinear", "12 full-screen layers, depth test, textured: bilinear, magnified"),
                       ("large_trilinear", "12 full-screen layers, depth test, textured: trilinear, minified")]:
        row = [title]
        for t in (1, 2):
            b = by_prefix(fill, f"fill/{key}/threads:{t}")
            if not b:
                row.append("n/a")
                continue
            cell = f"{b['pixels/s'] / 1e6:.1f}"
            if key.startswith("small"):
                cell += f" ({b['tris/s'] / 1e6:.1f} Mtris/s)"
            row.append(cell)
        rows.append(row)
    out += table(["case", "1 thread", "2 threads"], rows)
    return "\n".join(out)


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    results_dir = sys.argv[1]
    if len(sys.argv) == 2:
        print(make(results_dir, os.getcwd()))
        return
    readme = sys.argv[2]
    with open(readme) as f:
        text = f.read()
    if text.count(BEGIN) != 1 or text.count(END) != 1 or text.index(BEGIN) > text.index(END):
        sys.exit(f"{readme}: needs exactly one {BEGIN} ... {END} block")
    body = make(results_dir, os.path.dirname(os.path.abspath(readme)))
    head, rest = text.split(BEGIN)
    _, tail = rest.split(END)
    with open(readme, "w") as f:
        f.write(head + BEGIN + "\n" + body + "\n" + END + tail)
    print(body)


if __name__ == "__main__":
    main()

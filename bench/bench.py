#!/usr/bin/env python3
"""Measures the suite and writes docs/performance.md with its plots (Python 3 standard library;
gnuplot, glmark2, assimp and Xvfb from Debian: `.ci/install-deps --bench`).

    bench/bench.py [--build-dir build] [--duration SECONDS] [--skip-ctest] [--skip-build]

Every sample runs headless with `--benchmark` at 800x600 on Mesa lavapipe, without validation.
Then: frame time against triangle count (13_more_polygons' tessellations) and against
resolution (10_full_lighting, 256x256 to 2048x2048); glmark2 on llvmpipe (OpenGL) beside the
suite on the same horse model, both frames with an unlit fragment shader (the floor under the
per-pixel comparison), the suite's per-pixel shader taken apart step by step down to glmark2's
ported and the unlit one, glmark2's shader in the suite's frame at one and two rasterizer
threads; 10_full_lighting built with one, two and three frames in flight; the start-up levers
(ICD selection, Mesa's device-selection layer, huge pages for malloc, Mesa's shader cache,
readback and image encoding); the whole ctest suite; a clean build and a one-shader rebuild.
Progress goes to stderr; the report replaces docs/performance.md and docs/images/performance/.
"""

import argparse
import json
import os
import platform
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
PLOTS = DOCS / "images" / "performance"
LAVAPIPE = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
GLMARK2_DATA = Path("/usr/share/glmark2")
SIZE = "800x600"
# The suite's frame rate over glmark2's that the per-pixel comparison must reach.
TARGET_RATIO = 1.25
TARGET_STARTUP_MS = 150
TARGET_CTEST_S = 10
TARGET_BUILD_S = 120
TARGET_REBUILD_S = 3

LINE = re.compile(r"^benchmark: (.*)$", re.M)


def progress(text):
    print(f"[{time.strftime('%H:%M:%S')}] {text}", file=sys.stderr, flush=True)


def lavapipe_env(**extra):
    """The environment the suite is measured in, as the test presets run it: lavapipe selected
    directly, without Mesa's device-selection layer (an implicit layer that only orders the
    devices found), and malloc's heap in transparent huge pages. A value of None in `extra`
    removes that variable."""
    env = dict(os.environ)
    if Path(LAVAPIPE).exists():
        env["VK_DRIVER_FILES"] = LAVAPIPE
    env["NODEVICE_SELECT"] = "1"
    env["GLIBC_TUNABLES"] = "glibc.malloc.hugetlb=1"
    env.update(extra)
    return {k: v for k, v in env.items() if v is not None}


def children_cpu():
    """CPU seconds (user + system) of every child process waited for so far."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def benchmark(bin_dir, sample, args=(), duration=2.0, size=SIZE, env=None):
    """Runs one sample's --benchmark and returns its summary as a dict of numbers, with the
    process's CPU time as cpu_s and, as start_ms, the start-up on this process's clock: from just
    before the spawn to the first frame finished (the sample's own startup_ms counts from its
    start as the kernel records it, rounded down to 10 ms)."""
    command = [str(bin_dir / sample), "--headless", "--benchmark", "--duration", str(duration),
               "--size", size, *args]
    cpu = children_cpu()
    spawned = time.clock_gettime(time.CLOCK_BOOTTIME)
    result = subprocess.run(command, capture_output=True, text=True,
                            env=env or lavapipe_env(), timeout=duration + 120)
    cpu = children_cpu() - cpu
    match = LINE.search(result.stdout)
    if result.returncode != 0 or not match:
        raise SystemExit(f"bench: {' '.join(command)} failed ({result.returncode}): "
                         f"{result.stderr.strip()}")
    out = {}
    for field in match.group(1).split():
        key, value = field.split("=", 1)
        try:
            out[key] = float(value)
        except ValueError:
            out[key] = value
    out["cpu_s"] = cpu
    out["start_ms"] = (out["first_frame_at"] - spawned) * 1000
    return out


def glmark2(benchmark_text, duration, env=None, data_path=None):
    """glmark2's frame rate for one benchmark, off-screen at 800x600 under Xvfb."""
    command = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", "glmark2", "--off-screen",
               "-s", SIZE, "-b", f"{benchmark_text}:duration={duration}"]
    if data_path:
        command[5:5] = ["--data-path", str(data_path)]
    cpu = children_cpu()
    result = subprocess.run(command, capture_output=True, text=True, timeout=duration + 120,
                            env=env)
    cpu = children_cpu() - cpu
    match = re.search(r"FPS: (\d+) FrameTime: ([\d.]+) ms", result.stdout)
    if not match:
        raise SystemExit(f"bench: {' '.join(command)} gave no FPS line:\n{result.stdout}"
                         f"{result.stderr}")
    renderer = re.search(r"GL_RENDERER:\s*(.*)", result.stdout)
    return {"fps": float(match.group(1)), "ms": float(match.group(2)), "cpu_s": cpu,
            "frames": float(match.group(1)) * duration,
            "renderer": renderer.group(1).strip() if renderer else "?",
            "command": " ".join(command[:4] + [f"'{command[4]}'"] + command[5:])}


def timed(command, **kwargs):
    start = time.monotonic()
    result = subprocess.run(command, capture_output=True, text=True, **kwargs)
    return time.monotonic() - start, result


def registry(build_dir):
    """The sample ids in course order, from the registry.json the build wrote."""
    path = build_dir / "registry.json"
    if not path.is_file():
        raise SystemExit(f"bench: {path} is missing: configure and build the project first")
    return [sample["id"] for sample in json.loads(path.read_text())]


def context():
    def run(*cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True).stdout.strip()
        except OSError:
            return "?"
    cpu = "?"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    return {
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "cpu": cpu,
        "nproc": os.cpu_count(),
        "load": Path("/proc/loadavg").read_text().split()[:3],
        "kernel": platform.release(),
        "mesa": run("dpkg-query", "-W", "-f=${Version}", "mesa-vulkan-drivers"),
        "glmark2": run("dpkg-query", "-W", "-f=${Version}", "glmark2-x11"),
    }


def plot(name, title, xlabel, points, logx=False):
    """A line plot of (x, y) points as docs/images/performance/NAME.png, by gnuplot."""
    PLOTS.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", suffix=".dat", delete=False) as data:
        for x, y in points:
            data.write(f"{x} {y}\n")
    script = "\n".join([
        "set terminal pngcairo size 720,420 font 'sans,10'",
        f"set output '{PLOTS / name}'",
        f"set title '{title}'",
        f"set xlabel '{xlabel}'",
        "set ylabel 'median frame time (ms)'",
        "set grid",
        "set key off",
        "set yrange [0:*]",
        "set logscale x 2" if logx else "",
        f"plot '{data.name}' using 1:2 with linespoints pt 7 lw 2",
    ])
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.unlink(data.name)
    return f"images/performance/{name}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build-dir", default=str(ROOT / "build"))
    parser.add_argument("--duration", type=float, default=2.0,
                        help="seconds each --benchmark measures (default 2)")
    parser.add_argument("--skip-ctest", action="store_true", help="do not time the ctest suite")
    parser.add_argument("--skip-build", action="store_true",
                        help="do not time a clean build and a one-shader rebuild")
    args = parser.parse_args()
    bin_dir = Path(args.build_dir).resolve() / "bin"
    for tool in ["gnuplot", "glmark2", "assimp", "xvfb-run"]:
        if not shutil.which(tool):
            raise SystemExit(f"bench: {tool} is not installed: run `.ci/install-deps --bench`")
    d = args.duration
    ctx = context()
    started = time.monotonic()
    md = []

    # --- every sample -------------------------------------------------------------------------
    samples = registry(bin_dir.parent)
    rows = []
    for i, sample in enumerate(samples, 1):
        progress(f"[{i}/{len(samples)}] {sample}")
        # The first run fills Mesa's shader disk cache, so the measured ones start warm.
        benchmark(bin_dir, sample, duration=0.1)
        rows.append((sample, benchmark(bin_dir, sample, duration=d)))
    # Start-up is the median of five runs: that one and four short ones, in turns over the
    # samples, so the machine's drift over the minutes falls on all of them alike. Five, as the
    # target holds for the worst sample, which single slow runs would otherwise decide.
    progress("start-up of every sample, four times more")
    starts = {sample: [r["start_ms"]] for sample, r in rows}
    for _ in range(4):
        for sample in samples:
            starts[sample].append(benchmark(bin_dir, sample, duration=0.1)["start_ms"])
    for sample, r in rows:
        r["start_ms"] = statistics.median(starts[sample])
    startups = [r["start_ms"] for _, r in rows]

    # --- frame time against triangle count ----------------------------------------------------
    triangles = []
    for segments in [4, 8, 16, 32, 64, 128, 256]:
        progress(f"13_more_polygons segments={segments}")
        r = benchmark(bin_dir, "13_more_polygons", ["--set", f"segments={segments}"], d)
        # make_sphere: `segments` around, segments / 2 rings, two triangles per quad.
        triangles.append((segments * (segments // 2) * 2, r["median_ms"]))

    # --- frame time against resolution --------------------------------------------------------
    resolution = []
    for side in [256, 512, 1024, 1536, 2048]:
        progress(f"10_full_lighting {side}x{side}")
        r = benchmark(bin_dir, "10_full_lighting", [], d, size=f"{side}x{side}")
        resolution.append((side, r["median_ms"]))

    # --- glmark2 beside the suite -------------------------------------------------------------
    progress("converting glmark2's horse.3ds to glTF with assimp")
    work = Path(tempfile.mkdtemp(prefix="lit-bench-"))
    horse = work / "horse.gltf"
    subprocess.run(["assimp", "export", str(GLMARK2_DATA / "models" / "horse.3ds"), str(horse),
                    "-fgltf2", "-gsn", "-tri"], capture_output=True, check=True)
    # glmark2's blinn-phong-inf: one light at infinity, white, a shininess-100 highlight.
    horse_light = "0,1,1"
    horse_args = ["--model", str(horse), "--set", "light_directional=on",
                  "--set", f"light_position={horse_light}", "--set", "shininess=100"]
    peers = []
    comparisons = [
        ("per-pixel Blinn-Phong, directional light, horse",
         "shading:shading=blinn-phong-inf:model=horse", "10_full_lighting", horse_args,
         "the same model and light kind; glmark2 turns the model, the suite holds it still"),
        ("per-vertex (Gouraud), horse", "shading:shading=gouraud:model=horse",
         "13_more_polygons", horse_args, "the same model; glmark2's light is a point light"),
        ("normal mapping", "bump:bump-render=normals", "16_normal_mapping", [],
         "not the same scene: glmark2 maps an asteroid, the suite its tiled quad"),
    ]
    # Three long runs of each, taken in turns, so a change in the machine's load falls on both;
    # the medians are compared. The CPU time per frame, from the difference between a long and
    # a short run (start-up cancels), depends less on how busy the machine is than wall time:
    # each long run is followed by a short one, and the median of the three differences is kept.
    long_s, short_s = max(d, 3.0), 1.0
    def cpu_ms_per_frame(long, short):
        return 1000 * (long["cpu_s"] - short["cpu_s"]) / (long["frames"] - short["frames"])
    # A difference of CPU ms as the page says it; on a noisy day it can have either sign.
    def more_or_less(delta):
        return f"{abs(delta):.2f} ms {'more' if delta >= 0 else 'less'}"
    # Three rounds of `runs` (key -> (what it runs, a function of the duration that runs it)),
    # each key in turn: a long run, then with `cpu` a short one right after it. Per key, the
    # first long run's line with the median fps, all three fps, and the median CPU ms per frame.
    def in_turns(runs, cpu=True):
        longs = {key: [] for key in runs}
        cpus = {key: [] for key in runs}
        for rep in range(3):
            for key, (what, run) in runs.items():
                progress(f"[{rep + 1}/3] {what}")
                longs[key].append(run(long_s))
                if cpu:
                    cpus[key].append(cpu_ms_per_frame(longs[key][-1], run(short_s)))
        return {key: dict(rs[0], fps=statistics.median(r["fps"] for r in rs),
                          all=[r["fps"] for r in rs],
                          cpu_ms=statistics.median(cpus[key]) if cpu else None)
                for key, rs in longs.items()}
    for label, peer, sample, sample_args, note in comparisons:
        benchmark(bin_dir, sample, sample_args, 0.1)
        measured = in_turns({
            "glmark2": (f"glmark2 {peer}", lambda t: glmark2(peer, t)),
            "suite": (f"{sample} {' '.join(sample_args)}",
                      lambda t: benchmark(bin_dir, sample, sample_args, t))})
        g, s = measured["glmark2"], measured["suite"]
        peers.append((label, peer, g, sample, sample_args, s, note))
        print(f"{label}: glmark2 {g['fps']:.0f} fps, suite {s['fps']:.0f} fps, "
              f"ratio {s['fps'] / g['fps']:.2f}x (CPU ms per frame {g['cpu_ms']:.2f} against "
              f"{s['cpu_ms']:.2f})", flush=True)

    # Where the per-pixel gap is: 10_full_lighting on the horse with its fragment shader
    # replaced, from a copy of the build tree (the samples find their shaders beside their
    # executable), so only the lighting changes. Unlit (one constant colour) is the floor of the
    # suite's frame; glmark2's own shader, ported, is the same frame doing glmark2's work; and
    # between the sample's shader and the unlit one, the sample's taken apart: each step is the
    # one before with one more part of the work left out (the pictures are no longer the
    # lecture's; these measure cost only).
    def variant_tree(name, source, vertex_source=None):
        tree = work / name
        (tree / "bin").mkdir(parents=True)
        shutil.copy2(bin_dir / "10_full_lighting", tree / "bin")
        shutil.copytree(bin_dir.parent / "shaders", tree / "shaders")
        for linked in ["assets", "lib"]:
            (tree / linked).symlink_to(bin_dir.parent / linked)
        shaders = [("10_full_lighting.frag", source),
                   ("04_lighting_components.vert", vertex_source)]
        for shader, text in shaders:
            if text is None:
                continue
            path = work / f"{name}-{shader}"
            path.write_text(text)
            subprocess.run(["glslangValidator", "--quiet", "--target-env", "vulkan1.3",
                            f"-I{ROOT / 'shaders' / 'common'}", "-o",
                            str(tree / "shaders" / f"{shader}.spv"), str(path)], check=True)
        benchmark(tree / "bin", "10_full_lighting", horse_args, 0.1)
        return tree
    head = """#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"
layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;
void main() {
    vec3 P = v_position, N = normalize(v_normal);
    vec3 L = normalize(scene.light_position.xyz);
"""
    local_viewer = "    vec3 V = normalize(scene.eye.xyz - P);\n"
    viewer_at_infinity = "    vec3 V = vec3(0.0, 0.0, 1.0);\n"
    terms = """    vec3 ambient = ambient_term(scene.light_ambient.rgb, scene.material_ambient.rgb);
    vec3 diffuse = diffuse_term(N, L, scene.light_diffuse.rgb, scene.material_diffuse.rgb);
    vec3 specular = specular_term(N, L, V, scene.light_specular.rgb, scene.material_specular.rgb,
                                  scene.material_specular.w);
    out_color = vec4(scene.terms.x * ambient + scene.terms.y * diffuse + scene.terms.z * specular,
                     1.0);
}
"""
    products = """    vec3 ambient = scene.light_ambient.rgb;
    vec3 diffuse = diffuse_term(N, L, scene.light_diffuse.rgb, vec3(1.0));
    vec3 specular = specular_term(N, L, V, scene.light_specular.rgb, vec3(1.0),
                                  scene.material_specular.w);
    out_color = vec4(ambient + diffuse + specular, 1.0);
}
"""
    interpolated = """#version 460
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(0.5 * v_normal + 0.01 * v_position, 1.0); }
"""
    # glmark2's light-advanced.frag: light and material compiled in as constants, the viewer at
    # infinity. Only the light's direction comes from the frame (the Scene block), and the half
    # vector is normalised here rather than on glmark2's CPU.
    glmark2_source = """#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;
void main() {
    const vec3 light_ambient = vec3(0.1), light_diffuse = vec3(0.8), light_specular = vec3(0.8);
    const vec3 material_diffuse = vec3(0.0, 0.0, 1.0), material_specular = vec3(1.0);
    vec3 N = normalize(v_normal);
    vec3 L = normalize(scene.light_position.xyz);
    vec3 H = normalize(L + vec3(0.0, 0.0, 1.0));
    vec3 diffuse = material_diffuse * light_diffuse * max(dot(N, L), 0.0);
    vec3 specular = material_specular * light_specular * pow(max(dot(N, H), 0.0), 100.0);
    out_color = vec4(light_ambient + specular + diffuse, 1.0);
}
"""
    ladder = [
        ("sample", "the sample's `lighting()`, as built",
         (ROOT / "shaders" / "10_full_lighting.frag").read_text()),
        ("directional", "the light only at infinity: the distance to the light and the "
         "attenuation factor, computed at every pixel for either kind of light, left out",
         head + local_viewer + terms),
        ("viewer-at-infinity", "the viewer at infinity too: V = (0, 0, 1), so H is the same at "
         "every pixel", head + viewer_at_infinity + terms),
        ("products", "each term's light x material product and switch read as one value from "
         "the Scene block, as if multiplied once on the CPU",
         head + viewer_at_infinity + products),
        ("glmark2", "glmark2's shader, ported: its light and material as constants, no "
         "terminator check", glmark2_source),
        ("interpolated", "the normal and position interpolated and written, no lighting",
         interpolated),
        ("unlit", "one constant colour", "#version 460\nlayout(location = 0) out vec4 "
         "out_color;\nvoid main() { out_color = vec4(0.8, 0.3, 0.1, 1.0); }\n"),
    ]
    # What reading the Scene block costs a fragment shader: two shaders above without those
    # reads. glmark2's, with its light's direction a constant too (the one horse_args gives the
    # sample); and the sample's own, its Scene handed over by the vertex shader as a flat input,
    # read there once a vertex, which must draw the sample's picture (checked below).
    reads = [
        ("flat-scene", "the sample's `lighting()`, the Scene a flat input from the vertex shader",
         "sample"),
        ("glmark2-constant", "glmark2's shader, ported, its light's direction a constant too",
         "glmark2"),
    ]
    scene_block = ("layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock "
                   "{ Scene scene; };")
    def replaced(text, old, new):
        if old not in text:
            raise SystemExit(f"bench: the shader no longer has {old!r}; update bench/bench.py")
        return text.replace(old, new)
    flat_fragment = replaced(ladder[0][2], scene_block, "layout(location = 2) flat in Scene scene;")
    flat_vertex = replaced(
        replaced((ROOT / "shaders" / "04_lighting_components.vert").read_text(),
                 "layout(location = 1) out vec3 v_normal;",
                 "layout(location = 1) out vec3 v_normal;\n" + scene_block +
                 "\nlayout(location = 2) flat out Scene v_scene;"),
        "    gl_Position =", "    v_scene = scene;\n    gl_Position =")
    glmark2_constant = replaced(glmark2_source, "normalize(scene.light_position.xyz)",
                                f"normalize(vec3({horse_light}))")
    # 10_full_lighting on the horse from each of `bins` (key -> bin directory), in turns.
    def horse_in_turns(bins, what, cpu=True):
        return in_turns({key: (f"10_full_lighting on the horse, {what(key)}",
                               lambda t, d=directory: benchmark(d, "10_full_lighting", horse_args,
                                                                t))
                         for key, directory in bins.items()}, cpu)
    trees = {}
    for name, _, source in ladder:
        progress(f"10_full_lighting on the horse, {name} fragment shader: compiled")
        trees[name] = variant_tree(name, source)
    trees["flat-scene"] = variant_tree("flat-scene", flat_fragment, flat_vertex)
    trees["glmark2-constant"] = variant_tree("glmark2-constant", glmark2_constant)
    # Only where the Scene's values come from differs: the frame must be the sample's own.
    frames = []
    for directory in [bin_dir, trees["flat-scene"] / "bin"]:
        frames.append(work / f"frame-{len(frames)}.ppm")
        subprocess.run([str(directory / "10_full_lighting"), "--headless", *horse_args, "--size",
                        SIZE, "--output", str(frames[-1])], env=lavapipe_env(), check=True,
                       stdout=subprocess.DEVNULL)
    if frames[0].read_bytes() != frames[1].read_bytes():
        raise SystemExit("bench: the Scene as a flat input drew another picture than the sample")
    variants = horse_in_turns({name: tree / "bin" for name, tree in trees.items()},
                              lambda name: f"{name} fragment shader")
    variant_fps = {name: v["fps"] for name, v in variants.items()}
    variant_cpu = {name: v["cpu_ms"] for name, v in variants.items()}
    for name, fps in variant_fps.items():
        print(f"{name}: {fps:.0f} fps, {fps / peers[0][2]['fps']:.2f}x glmark2's lit frame; "
              f"{variant_cpu[name]:.2f} CPU ms per frame", flush=True)
    floor_fps, glmark2_fps = variant_fps["unlit"], variant_fps["glmark2"]
    glmark2_tree = trees["glmark2"]
    # glmark2's frame unlit the same way: its data directory copied with the shader replaced.
    glmark2_unlit = work / "glmark2-unlit"
    glmark2_unlit.mkdir()
    for entry in GLMARK2_DATA.iterdir():
        if entry.name != "shaders":
            (glmark2_unlit / entry.name).symlink_to(entry)
    shutil.copytree(GLMARK2_DATA / "shaders", glmark2_unlit / "shaders")
    (glmark2_unlit / "shaders" / "light-advanced.frag").write_text(
        "varying vec3 Normal;\nvoid main(void) { gl_FragColor = vec4(0.8, 0.3, 0.1, 1.0); }\n")
    # Lit and unlit in turns, with CPU ms per frame as above.
    lit_and_unlit = in_turns({
        data_path: (f"glmark2 on the horse, {'unlit' if data_path else 'lit'}",
                    lambda t, p=data_path: glmark2(peers[0][1], t, data_path=p))
        for data_path in [None, glmark2_unlit]})
    glmark2_fps_of = {k: m["fps"] for k, m in lit_and_unlit.items()}
    glmark2_cpu_of = {k: m["cpu_ms"] for k, m in lit_and_unlit.items()}
    print(f"glmark2 lit {glmark2_cpu_of[None]:.2f} and unlit {glmark2_cpu_of[glmark2_unlit]:.2f} "
          f"CPU ms per frame; the suite's {variant_cpu['sample']:.2f} and "
          f"{variant_cpu['unlit']:.2f}", flush=True)
    # The same two with one rasterizer thread and with two (llvmpipe and lavapipe both read
    # LP_NUM_THREADS; two is their default here), three runs of each in turns: how each frame
    # scales to the second thread, with the machine's drift falling on all four alike.
    progress("glmark2 and its shader in the suite's frame, one and two rasterizer threads")
    threads = {(who, n): [] for who in ("glmark2", "suite") for n in (1, 2)}
    for _ in range(3):
        for n in (1, 2):
            threads[("glmark2", n)].append(glmark2(
                peers[0][1], long_s, env=dict(os.environ, LP_NUM_THREADS=str(n)))["fps"])
            threads[("suite", n)].append(benchmark(
                glmark2_tree / "bin", "10_full_lighting", horse_args, long_s,
                env=lavapipe_env(LP_NUM_THREADS=str(n)))["fps"])
    threads = {k: statistics.median(v) for k, v in threads.items()}

    # --- frames in flight ---------------------------------------------------------------------
    # kFramesInFlight is a compile-time constant (framework/descriptors.hpp): 10_full_lighting
    # is built again from a copy of the sources with each other count from one to three, and
    # the three builds render the horse in turns.
    declared = re.search(r"kFramesInFlight = (\d+);",
                         (ROOT / "framework" / "descriptors.hpp").read_text())
    if not declared:
        raise SystemExit("bench: no kFramesInFlight = N; in framework/descriptors.hpp")
    suite_in_flight = int(declared.group(1))
    in_flight_bins = {suite_in_flight: bin_dir}
    for n in sorted({1, 2, 3} - {suite_in_flight}):
        progress(f"10_full_lighting built with {n} frame{'s' if n > 1 else ''} in flight")
        src = work / f"in-flight-{n}"
        # The sources without the repository and the build trees at the top.
        shutil.copytree(ROOT, src, ignore=lambda d, names: [
            e for e in names if Path(d) == ROOT and (e == ".git" or e.startswith("build"))])
        header = src / "framework" / "descriptors.hpp"
        header.write_text(header.read_text().replace(declared.group(0),
                                                     f"kFramesInFlight = {n};"))
        subprocess.run(["cmake", "--preset", "default", "-B", str(src / "build")], cwd=src,
                       capture_output=True, check=True)
        subprocess.run(["cmake", "--build", str(src / "build"), "--target", "10_full_lighting"],
                       capture_output=True, check=True)
        in_flight_bins[n] = src / "build" / "bin"
        benchmark(in_flight_bins[n], "10_full_lighting", horse_args, 0.1)
    in_flight = {n: m["fps"] for n, m in horse_in_turns(dict(sorted(in_flight_bins.items())),
                                                          lambda n: f"{n} in flight",
                                                          cpu=False).items()}

    # --- start-up levers ----------------------------------------------------------------------
    progress("start-up levers")
    def median_of(n, sample, args=(), env=None, key="start_ms"):
        return statistics.median(
            benchmark(bin_dir, sample, args, 0.1, env=env)[key] for _ in range(n))
    # 01_unlit with each lever left out, in turns, so the machine's drift over the minute falls
    # on all of them alike.
    variants = {"direct": ((), None),
                "scan": ((), lavapipe_env(VK_DRIVER_FILES=None)),
                "device_select": ((), lavapipe_env(NODEVICE_SELECT=None)),
                "small_pages": ((), lavapipe_env(GLIBC_TUNABLES=None)),
                "validation": (("--validation",), None)}
    lever_runs = {name: [] for name in variants}
    for _ in range(7):
        for name, (extra, env) in variants.items():
            lever_runs[name].append(
                benchmark(bin_dir, "01_unlit", extra, 0.1, env=env)["start_ms"])
    levers = {name: statistics.median(values) for name, values in lever_runs.items()}
    cache_off = lavapipe_env(MESA_SHADER_CACHE_DISABLE="true")
    levers["cold_first"] = median_of(3, "10_full_lighting", env=cache_off, key="first_frame_ms")
    levers["cold_start"] = median_of(3, "10_full_lighting", env=cache_off)
    levers["warm_first"] = median_of(3, "10_full_lighting", key="first_frame_ms")
    levers["warm_start"] = median_of(3, "10_full_lighting")
    one = [str(bin_dir / "10_full_lighting"), "--headless", "--size", SIZE, "--output"]
    for ext in ["ppm", "png", "tif"]:
        times = [timed(one + [str(work / f"frame.{ext}")], env=lavapipe_env())[0]
                 for _ in range(3)]
        levers[ext] = statistics.median(times) * 1000
    help_time = statistics.median(
        timed([str(bin_dir / "01_unlit"), "--help"])[0] for _ in range(5)) * 1000

    # --- the ctest suite ----------------------------------------------------------------------
    ctest = None
    if not args.skip_ctest:
        progress("ctest --preset default (the whole suite)")
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        seconds, result = timed(["ctest", "--preset", "default"], cwd=ROOT)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
        log = Path(args.build_dir) / "bench-ctest.log"
        log.write_text(result.stdout + result.stderr)
        progress(f"ctest took {seconds:.0f} s; its output is in {log}")
        summary = re.search(r"(\d+% tests passed, \d+ tests failed out of \d+)", result.stdout)
        labels = re.findall(r"^(\w+)\s+=\s+([\d.]+) sec\*proc \((\d+) tests?\)", result.stdout, re.M)
        ctest = (seconds, summary.group(1) if summary else "no summary line", labels, cpu)

    # --- a clean build and a one-shader rebuild -----------------------------------------------
    build = None
    if not args.skip_build:
        tree = work / "build"
        progress(f"clean build in {tree}")
        subprocess.run(["cmake", "--preset", "default", "-B", str(tree)], cwd=ROOT,
                       capture_output=True, check=True)
        clean, result = timed(["cmake", "--build", str(tree)])
        if result.returncode != 0:
            raise SystemExit(f"bench: the clean build failed:\n{result.stdout[-2000:]}")
        shader = ROOT / "shaders" / "10_full_lighting.frag"
        os.utime(shader)
        progress("rebuild after touching shaders/10_full_lighting.frag")
        rebuild, _ = timed(["cmake", "--build", str(tree)])
        build = (clean, rebuild)
    shutil.rmtree(work, ignore_errors=True)

    # --- plots and the page -------------------------------------------------------------------
    progress("plots and docs/performance.md")
    tri_png = plot("triangles.png", "13\\_more\\_polygons at 800x600: one sphere, per-vertex "
                   "lighting", "triangles", triangles, logx=True)
    res_png = plot("resolution.png", "10\\_full\\_lighting: per-pixel lighting",
                   "square frame side (pixels)", resolution)
    load_end = Path("/proc/loadavg").read_text().split()[:3]
    total = time.monotonic() - started

    def ok(good):
        return "met" if good else "**not met**"

    md += [
        "# Performance",
        "",
        "This page is written by the bench, `bench/bench.py` (see the README's Benchmarks "
        "section); edit the script, not the page. Nothing here is a GPU benchmark: the suite runs "
        "on Mesa lavapipe, a software Vulkan driver, whose speed matters because every test "
        "runs samples.",
        "",
        "## Where it was measured",
        "",
        f"- {ctx['date']}, {ctx['cpu']}, `nproc` {ctx['nproc']}, Linux {ctx['kernel']}",
        f"- Mesa {ctx['mesa']} (lavapipe for the suite, "
        f"`VK_DRIVER_FILES={LAVAPIPE}`, `NODEVICE_SELECT=1` and "
        "`GLIBC_TUNABLES=glibc.malloc.hugetlb=1`, as the test presets run it; "
        f"llvmpipe for glmark2 {ctx['glmark2']})",
        f"- load average {' '.join(ctx['load'])} at the start, {' '.join(load_end)} at the end "
        f"(1, 5, 15 min); the bench took {total:.0f} s. A load above the core count means other "
        "work shared the CPUs, and every figure below is then an upper bound.",
        "- build: `cmake --preset default` (RelWithDebInfo), validation off unless stated",
        "",
        "## Targets",
        "",
        "| target | measured | |",
        "|---|---|---|",
    ]
    pp = peers[0]
    ratio = pp[5]["fps"] / pp[2]["fps"]
    md.append(f"| per-pixel Blinn-Phong at least {TARGET_RATIO}x glmark2's fps | "
              f"{ratio:.2f}x ({pp[5]['fps']:.0f} / {pp[2]['fps']:.0f} fps; by CPU time per frame "
              f"{pp[2]['cpu_ms'] / pp[5]['cpu_ms']:.2f}x) | {ok(ratio >= TARGET_RATIO)} |")
    md.append(f"| start-up to first frame at most {TARGET_STARTUP_MS} ms (warm shader cache) | "
              f"median {statistics.median(startups):.0f} ms, worst {max(startups):.0f} ms over "
              f"{len(startups)} samples | {ok(max(startups) <= TARGET_STARTUP_MS)} |")
    if ctest:
        md.append(f"| whole ctest suite at most {TARGET_CTEST_S} s wall, validation on | "
                  f"{ctest[0]:.0f} s ({ctest[1]}) | {ok(ctest[0] <= TARGET_CTEST_S)} |")
    if build:
        md.append(f"| clean build at most {TARGET_BUILD_S} s | {build[0]:.0f} s | "
                  f"{ok(build[0] <= TARGET_BUILD_S)} |")
        md.append(f"| one shader touched: rebuild at most {TARGET_REBUILD_S} s | {build[1]:.1f} s | "
                  f"{ok(build[1] <= TARGET_REBUILD_S)} |")
    md += [
        "",
        "## Every sample at 800x600",
        "",
        "```sh",
        f"build/bin/NN_name --headless --benchmark --duration {d:g} --size {SIZE}",
        "```",
        "",
        "after one short run that fills Mesa's shader disk cache. Frames are rendered back to "
        "back, two in flight, nothing read back; the frame time is the interval between "
        "consecutive frames after half a second of warm-up. Start-up is from the bench's clock "
        "just before it spawns the sample to the first frame finished (the line's "
        "`first_frame_at`), the median of five runs taken in turns over the samples; the first "
        "frame alone is where lavapipe compiles the pipelines' shaders (less with the cache "
        "warm).",
        "",
        "| sample | fps | median frame ms | p95 frame ms | start-up ms | first frame ms |",
        "|---|---|---|---|---|---|",
    ]
    for sample, r in rows:
        md.append(f"| `{sample}` | {r['fps']:.0f} | {r['median_ms']:.2f} | {r['p95_ms']:.2f} | "
                  f"{r['start_ms']:.0f} | {r['first_frame_ms']:.0f} |")
    md += [
        "",
        "## Frame time against triangles and resolution",
        "",
        f"`13_more_polygons --set segments=N` for N = 4 to 256 (N x N/2 quads), at {SIZE}, and "
        "`10_full_lighting` at square sizes from 256 to 2048:",
        "",
        f"![Frame time against triangle count]({tri_png})",
        "",
        f"![Frame time against resolution]({res_png})",
        "",
        "| triangles | median ms |",
        "|---|---|",
    ]
    md += [f"| {t} | {ms:.2f} |" for t, ms in triangles]
    md += ["", "| frame | median ms |", "|---|---|"]
    md += [f"| {s}x{s} | {ms:.2f} |" for s, ms in resolution]
    md += [
        "",
        "## Beside glmark2",
        "",
        "glmark2 (OpenGL on Mesa's llvmpipe, the same LLVM back end as lavapipe) off-screen "
        "under Xvfb at 800x600, and the suite headless at 800x600, in the same bench run. The "
        "horse is glmark2's own `horse.3ds`, converted to glTF by assimp at bench time:",
        "",
        "```sh",
        "assimp export /usr/share/glmark2/models/horse.3ds horse.gltf -fgltf2 -gsn -tri",
        "```",
        "",
        "Each side ran three times, in turns; fps is the median (all three in brackets), and "
        "the ratio is the suite's fps over glmark2's. CPU ms per frame is the CPU time (user and "
        "system, every thread) of a long run less that of the 1 s run after it, over the frames "
        "between, the median of the three: less sensitive to the other work on the machine than "
        "fps.",
        "",
        "| what | glmark2 | fps | CPU ms / frame | suite | fps | CPU ms / frame | suite / glmark2 (fps) | note |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for label, peer, g, sample, sample_args, s, note in peers:
        shown = " ".join(a if "/" not in a else "horse.gltf" for a in sample_args)
        def runs(r):
            return ", ".join(f"{x:.0f}" for x in r["all"])
        md.append(f"| {label} | `-b {peer}` | {g['fps']:.0f} ({runs(g)}) | {g['cpu_ms']:.2f} | "
                  f"`{' '.join([sample, shown]).strip()}` | {s['fps']:.0f} ({runs(s)}) | "
                  f"{s['cpu_ms']:.2f} | {s['fps'] / g['fps']:.2f}x | {note} |")
    md += [
        "",
        f"glmark2 ran as `{peers[0][2]['command']}` (renderer: {peers[0][2]['renderer']}); the "
        "suite as `NN_name --headless --benchmark --duration "
        f"{long_s:g} --size {SIZE} ...`.",
        "",
        "The two per-pixel shaders do not do the same work. glmark2's blinn-phong-inf "
        "(`light-advanced.frag`) has its light, material and half vector compiled in as "
        "constants, with the viewer at infinity, so H is the same at every pixel: a pixel costs "
        "one normalize, two dot products and a pow. The suite's `lighting()` evaluates the "
        "lecture's equation with a local viewer, V and H at every pixel, from the Scene block's "
        "light, material, attenuation and term switches. That work is the lesson; the CPU time "
        "per frame measures what it costs.",
        "",
        f"What is left of the suite's frame without lighting: the same `10_full_lighting` run "
        f"with its fragment shader replaced by one constant colour (a copy of the build tree, "
        f"the shader compiled by glslangValidator at bench time) renders {floor_fps:.0f} fps "
        f"(median of three), {floor_fps / peers[0][2]['fps']:.2f}x glmark2's lit frame: the "
        f"vertex work, binning, clearing and depth testing take that time whatever the lighting "
        f"costs. " + (f"{TARGET_RATIO}x glmark2 would need the lit frame faster than the unlit "
                      f"one." if floor_fps < TARGET_RATIO * peers[0][2]["fps"] else
                      f"{TARGET_RATIO}x glmark2 leaves the lighting "
                      f"{1000 / (TARGET_RATIO * peers[0][2]['fps']) - 1000 / floor_fps:.2f} ms "
                      f"of the frame.") +
        f" glmark2 unlit the same way (a copy of its data directory with `light-advanced.frag` "
        f"one constant colour, `--data-path`), three runs in turns with three lit ones, takes "
        f"{glmark2_cpu_of[glmark2_unlit]:.2f} CPU ms a frame ({glmark2_fps_of[glmark2_unlit]:.0f}"
        f" fps) against {glmark2_cpu_of[None]:.2f} lit ({glmark2_fps_of[None]:.0f} fps); the "
        f"suite's unlit frame takes {variant_cpu['unlit']:.2f}. By CPU time, glmark2's frame "
        f"lit takes {more_or_less(glmark2_cpu_of[None] - glmark2_cpu_of[glmark2_unlit])} than "
        f"unlit, the suite's {more_or_less(variant_cpu['sample'] - variant_cpu['unlit'])}.",
        "",
        f"The same frame with glmark2's shader ported in its place (its constants, the viewer at "
        f"infinity; the light's direction from the Scene block) renders {glmark2_fps:.0f} fps, "
        f"{glmark2_fps / peers[0][2]['fps']:.2f}x glmark2, in {variant_cpu['glmark2']:.2f} CPU "
        f"ms a frame against glmark2's {glmark2_cpu_of[None]:.2f} (its lit runs above); below, "
        f"what its three reads of the Scene block cost." +
        f" By rasterizer threads (`LP_NUM_THREADS`, three runs of each in turns): glmark2 "
        f"{threads[('glmark2', 1)]:.0f} fps with one and {threads[('glmark2', 2)]:.0f} with two "
        f"({threads[('glmark2', 2)] / threads[('glmark2', 1)]:.2f}x), the suite with glmark2's "
        f"shader {threads[('suite', 1)]:.0f} and {threads[('suite', 2)]:.0f} "
        f"({threads[('suite', 2)] / threads[('suite', 1)]:.2f}x); with one thread each the "
        f"suite renders {threads[('suite', 1)] / threads[('glmark2', 1)]:.2f}x glmark2's fps.",
        "",
        "The sample's shader taken apart, on the same frame (each row is the one above with one "
        "more part of the work left out, its fragment shader compiled into a copy of the build "
        "tree as above; fps the median of three runs, CPU ms per frame as for the peers; the "
        "pictures are no longer the lecture's, these rows measure cost only):",
        "",
        "| fragment shader | fps | CPU ms / frame | CPU ms less than the row above |",
        "|---|---|---|---|",
    ]
    for i, (name, label, _) in enumerate(ladder):
        saved = f"{variant_cpu[ladder[i - 1][0]] - variant_cpu[name]:.2f}" if i else ""
        md.append(f"| {label} | {variant_fps[name]:.0f} | {variant_cpu[name]:.2f} | {saved} |")
    flat_cpu, sample_cpu = variant_cpu["flat-scene"], variant_cpu["sample"]
    constant_cpu, ported_cpu = variant_cpu["glmark2-constant"], variant_cpu["glmark2"]
    lit_cpu = glmark2_cpu_of[None]
    md += [
        "",
        "lavapipe runs a fragment shader on eight pixels at once (AVX2's 256-bit registers), "
        "every instruction for all eight, so both sides of a choice are evaluated. And every "
        "value it reads from a uniform block is read pixel by pixel: in Mesa 22.3, whose source "
        "this was read in, gallivm has no uniform path for fragment shaders (a group of eight "
        "may start with its first pixel inactive; `invocation_0_must_be_active` in "
        "`lp_bld_nir_soa.c`), so each value is eight "
        "loads and a bounds check in every group of eight pixels. `lighting()` names 32 of the "
        "Scene block's values (light, material, attenuation, switches, eye), glmark2's ported "
        "shader 3 (the light's direction); glmark2's own shader reads none, its values are "
        "constants folded away when it is compiled. The same two shaders without those reads, "
        "on the same frame (measured in turns with the rows above; glmark2's lit frame, "
        f"measured in turns with its unlit one, takes {lit_cpu:.2f} CPU ms):",
        "",
        "| fragment shader | fps | CPU ms / frame | glmark2 / suite (CPU ms per frame) |",
        "|---|---|---|---|",
    ]
    for name, label, base in reads:
        for key, text in [(base, next(l for n, l, _ in ladder if n == base)), (name, label)]:
            md.append(f"| {text} | {variant_fps[key]:.0f} | {variant_cpu[key]:.2f} | "
                      f"{lit_cpu / variant_cpu[key]:.2f}x |")
    md += [
        "",
        f"Without its three reads, glmark2's shader takes {more_or_less(constant_cpu - ported_cpu)}"
        f" CPU time a frame ({constant_cpu:.2f} against {ported_cpu:.2f}; glmark2 {lit_cpu:.2f}). "
        f"The sample's `lighting()` with the Scene as a flat input draws the same picture, byte "
        f"for byte (the bench checks), in {flat_cpu:.2f} CPU ms against {sample_cpu:.2f} "
        f"({lit_cpu / flat_cpu:.2f}x glmark2's lit frame by the same measure, against "
        f"{lit_cpu / sample_cpu:.2f}x). The suite keeps the uniform block: passing the light and "
        f"material through every vertex shader as vertex outputs is a workaround for one driver, "
        f"which a reader of the lesson would have to unlearn on any other. " + (
            f"Even that frame, at {variant_fps['flat-scene']:.0f} fps, is short of the target "
            f"({TARGET_RATIO}x glmark2's {peers[0][2]['fps']:.0f})."
            if variant_fps["flat-scene"] < TARGET_RATIO * peers[0][2]["fps"] else
            f"That frame, at {variant_fps['flat-scene']:.0f} fps, would meet the target "
            f"({TARGET_RATIO}x glmark2's {peers[0][2]['fps']:.0f})."),
        "",
        "## Frames in flight",
        "",
        f"The framework records a frame while the device still renders the one before it "
        f"(`kFramesInFlight` in `framework/descriptors.hpp`, {suite_in_flight}). "
        f"`10_full_lighting` on the horse as above, built again from a copy of the sources with "
        f"each count (three runs of each, in turns; fps the median):",
        "",
        "| frames in flight | fps | ms per frame |",
        "|---|---|---|",
    ]
    md += [f"| {n}{' (the suite)' if n == suite_in_flight else ''} | {fps:.0f} | "
           f"{1000 / fps:.2f} |" for n, fps in sorted(in_flight.items())]
    md += [
        "",
        "## What start-up is made of",
        "",
        f"Medians of `01_unlit` (seven runs of each row, in turns) and `10_full_lighting` (three) "
        f"runs with `--benchmark --duration 0.1` at {SIZE}:",
        "",
        "| lever | with | without |",
        "|---|---|---|",
        f"| select lavapipe directly (`VK_DRIVER_FILES`) instead of the loader trying every "
        f"installed ICD (`01_unlit` start-up) | {levers['direct']:.0f} ms | {levers['scan']:.0f} ms |",
        f"| leave out Mesa's device-selection layer (`NODEVICE_SELECT=1`), an implicit layer that "
        f"only orders the devices found (`01_unlit` start-up) | {levers['direct']:.0f} ms | "
        f"{levers['device_select']:.0f} ms |",
        f"| malloc's heap in transparent huge pages (`GLIBC_TUNABLES=glibc.malloc.hugetlb=1`): "
        f"fewer page faults, which were half of a process's start (`01_unlit` start-up) | "
        f"{levers['direct']:.0f} ms | {levers['small_pages']:.0f} ms |",
        f"| Mesa's shader disk cache (`MESA_SHADER_CACHE_DISABLE=true` without): "
        f"`10_full_lighting` first frame | {levers['warm_first']:.0f} ms | "
        f"{levers['cold_first']:.0f} ms |",
        f"| the same, start-up to first frame | {levers['warm_start']:.0f} ms | "
        f"{levers['cold_start']:.0f} ms |",
        f"| `--validation` (the core layer with synchronization validation, as every test runs): "
        f"`01_unlit` start-up | {levers['validation']:.0f} ms | {levers['direct']:.0f} ms |",
        f"| one frame read back and written as PNG (the suite's own encoder, zlib at level 3) or "
        f"PPM, against TIFF (OpenImageIO, loaded on first use), whole process | "
        f"{levers['png']:.0f} ms (PNG), "
        f"{levers['ppm']:.0f} ms (PPM) | {levers['tif']:.0f} ms (TIFF) |",
        "",
        f"`01_unlit --help`, which creates no Vulkan instance, takes {help_time:.0f} ms: "
        "OpenImageIO is a module loaded only to read or write an image other than PPM and "
        "8-bit PNG, and "
        "tinygltf is confined to `framework/gltf.cpp`.",
        "",
    ]
    if ctest:
        md += ["## The suite", "", "```sh", "time ctest --preset default", "```", "",
               f"{ctest[0]:.0f} s of wall time: {ctest[1]}. Test time by label, summed over "
               "processes (ctest runs several at once, so this exceeds the wall time):", "",
               "| label | tests | test time |", "|---|---|---|"]
        md += [f"| `{name}` | {count} | {float(t):.0f} s |" for name, t, count in ctest[2]]
        cores = os.cpu_count() or 1
        md += ["", f"The run used {ctest[3]:.0f} s of CPU time (user and system, every process), "
               f"so on {cores} idle cores it cannot take less than {ctest[3] / cores:.0f} s of wall "
               "time. Rendering is a small part of it: a test frame of 160x120 takes a few "
               "milliseconds, while every process pays the start-up measured above (loading "
               "lavapipe's LLVM and the validation layer, instance, device, pipelines). To "
               "start as few as it can, each sample test program renders all its frames, its docs "
               "pictures and its best-practices check through one sample process (`--batch`), "
               "and is one ctest test; the window tests run as three shards with an X server "
               "each. What is left is a process per window test (a window of its own, and the "
               "headless frame it is compared with), the runs that test a sample's own "
               "start-up options and failures, Chromium and mkdocs for the docs site.", ""]
    if build:
        md += ["## Building", "", "```sh", "cmake --preset default -B /tmp/b && time cmake --build /tmp/b",
               "touch shaders/10_full_lighting.frag && time cmake --build /tmp/b", "```", "",
               f"Clean build {build[0]:.0f} s; rebuild after touching one shader {build[1]:.1f} s.",
               "",
               "Most of a clean build is the test files: GoogleTest's macros, the harness and the "
               "oracle in each of some thirty executables. RelWithDebInfo compiles with line "
               "tables only (`-g1`; the debug preset keeps full `-g`); the test files at `-O1`, "
               "their libraries at `-O2` (at `-O0` the test files would hand the optimised "
               "harness their unoptimised instances of glm's templates, and the tests would run "
               "several times slower); the test files share one precompiled header (GoogleTest, "
               "the harness, the oracle) built once with `oracle_test`, and the samples another, "
               "of the framework's headers. The framework's own files and the generated files "
               "with each sample's registry line include neither: loading a precompiled header "
               "costs about a second, more than they take to parse. The tests read their few "
               "structured lines without `<regex>`, whose templates cost seconds per file, and "
               "`imagecheck_test` writes its PNG fixtures (grey, grey and alpha, 16-bit) itself "
               "rather than through OpenImageIO's headers. Compile and link jobs are capped at "
               "the core count (a Ninja job pool): Ninja's default, two more jobs than cores, "
               "is slower on two cores, where the extra jobs only share them.",
               ""]
    (DOCS / "performance.md").write_text("\n".join(md))
    progress(f"wrote {DOCS / 'performance.md'} in {total:.0f} s")


if __name__ == "__main__":
    main()

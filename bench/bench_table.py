#!/usr/bin/env python3
"""Makes the benchmark table from what scripts/bench.sh recorded in DIR.

Inputs in DIR (any may be missing; its rows then say why):
  manimo_bench.json  Google Benchmark JSON of build/bench/manimo_bench (median aggregates)
  reference.json     bench/sklearn_reference.py (scikit-learn / SciPy / NumPy timings)
  cli_build.json     bench/time_command.py around `manimo build` (35 walks, --samples 2000)
  swiss_roll.json    bench/swiss_roll.py (exact and landmark ISOMAP on swiss rolls vs scikit-learn)
  editor_frames.txt  `manimo --bench-frames N` output (frames=N mean_ms=... p95_ms=... fps=...)
  editor_frames_build.txt  the same with --bench-build (a space building meanwhile)
  machine.json       date, CPU, cores, load averages, commit (written by scripts/bench.sh)
Ratio column: how many times better Manimo is than the reference (> 1: faster than the
reference, or inside the budget; < 1: slower / over budget), from wall time, with the
CPU-time ratio in brackets where both sides have CPU time.

usage: bench_table.py DIR [--update-doc docs/PERFORMANCE.md] | --self-test
"""
import json
import os
import re
import sys
import tempfile

BEGIN, END = "<!-- bench-table:begin -->", "<!-- bench-table:end -->"
FRAME_BUDGET_MS = 1000.0 / 60.0
BUILD_BUDGET_S = 5.0
LIVE_BUDGET_S = 0.100  # issue 12: a slider change to the new plot, 500-sample space
STARTUP_BUDGET_S = 2.0
BUILD_CPU_BUDGET_S = 1.0      # issue 12: `manimo build` of the 35 walks, --samples 2000
BUILD_MEMORY_BUDGET_MB = 150.0
SYNTHESIS_BUDGET_US = 50.0  # issue 12: synthesis stays under 50 us a call
FRAME_CPU_BUDGET_MS = 5.0   # issue 12: a frame that renders the view, 1280 x 720, Mesa


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


class Bench:
    """Google Benchmark results by run name (the median aggregate when repetitions ran)."""

    def __init__(self, data):
        self.runs = {}
        for b in (data or {}).get("benchmarks", []):
            name = b.get("run_name", b["name"])
            if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
                continue
            if name not in self.runs or b.get("aggregate_name") == "median":
                self.runs[name] = b

    def get(self, prefix):
        """(run, None) or (None, why)."""
        for name, b in self.runs.items():
            base = re.sub(r"/(iterations:\d+|process_time|real_time|manual_time)", "", name)
            if base == prefix:
                if b.get("error_occurred"):
                    return None, b.get("error_message", "error")
                return b, None
        return None, "not run"

    @staticmethod
    def seconds(b, key):
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
        return b[key] * scale


def fmt_time(s):
    if s is None:
        return "-"
    if s >= 1:
        return f"{s:.2f} s"
    if s >= 1e-3:
        return f"{s * 1e3:.3g} ms"
    return f"{s * 1e6:.3g} µs"


def fmt_ratio(wall, cpu=None):
    if wall is None:
        return "-"
    def num(x):
        return f"{x:.2f}" if x < 100 else f"{x:.0f}"

    text = f"{num(wall)}×"
    if cpu is not None:
        text += f" (CPU {num(cpu)}×)"
    return text


def rows_for(d):
    bench = Bench(load_json(os.path.join(d, "manimo_bench.json")))
    ref = load_json(os.path.join(d, "reference.json"))
    cli = load_json(os.path.join(d, "cli_build.json"))
    rows = []  # (what, manimo, manimo_cpu, reference, reference_value, ratio)

    def skipped(what, why, reference):
        why = why if why.lower().startswith("skipped") else f"skipped: {why}"
        rows.append((what, why, "", reference, "", ""))

    # 1. BVH parse.
    naive, naive_why = bench.get("BM_BvhParse_NaiveIostream")
    for name, what in [("BM_BvhParse_Manimo", "BVH parse, 92 Bandai files in memory (parse_bvh)"),
                       ("BM_BvhRead_Manimo", "BVH read, 92 Bandai files from disk cache (read_bvh)")]:
        b, why = bench.get(name)
        reference = "naive iostream `>>` parser (bench/naive_bvh_parser.cpp), same Motion"
        if not b:
            skipped(what, why, reference)
            continue
        mb = b["bytes_per_second"] / 1e6
        mine = f"{mb:.1f} MB/s, {b['frames_per_s'] / 1e3:.1f} k frames/s ({fmt_time(Bench.seconds(b, 'real_time'))})"
        cpu = fmt_time(Bench.seconds(b, "cpu_time"))
        if naive:
            nmb = naive["bytes_per_second"] / 1e6
            refv = f"{nmb:.1f} MB/s, {naive['frames_per_s'] / 1e3:.1f} k frames/s"
            ratio = fmt_ratio(naive["real_time"] / b["real_time"], naive["cpu_time"] / b["cpu_time"])
        else:
            refv, ratio = f"skipped: {naive_why}", "-"
        rows.append((what, mine, cpu, reference, refv, ratio))

    # 2. Pairwise distances and ISOMAP.
    sizes = (ref or {}).get("sizes", {})
    for arg, tag_hint in [(0, "n35"), (1, None)]:
        pd, why_pd = bench.get(f"BM_PairwiseDistances/set:{arg}")
        iso, why_iso = bench.get(f"BM_Isomap/set:{arg}")
        n = int(pd["n"]) if pd else (int(iso["n"]) if iso else None)
        tag = tag_hint or (f"n{n}" if n else None)
        r = sizes.get(tag) if tag else None
        label = f"n={n}" if n else ("n=35" if arg == 0 else "n~2000")
        src = "35 Bandai walks" if arg == 0 else "all samples of the built walk space"
        for b, why, what, refkeys in [
                (pd, why_pd, f"Pairwise feature distances, {label} ({src}; D={int(pd['feature_size']) if pd else '?'})",
                 [("scipy_pdist", "SciPy squareform(pdist(X))"), ("numpy_gram", "NumPy Gram-matrix distances")]),
                (iso, why_iso, f"ISOMAP, {label} (k={int(iso['k']) if iso else '?'}, d=2)",
                 [("sklearn_isomap", "scikit-learn Isomap(metric='precomputed').fit_transform")])]:
            for key, refname in refkeys:
                if not b:
                    skipped(what, why, refname)
                    continue
                wall, cpu = Bench.seconds(b, "real_time"), Bench.seconds(b, "cpu_time")
                if r and key in r:
                    rv = r[key]
                    refv = f"{fmt_time(rv['wall_s'])} (CPU {fmt_time(rv['cpu_s'])})"
                    ratio = fmt_ratio(rv["wall_s"] / wall, rv["cpu_s"] / cpu)
                else:
                    refv, ratio = "not run (see reference.json)", "-"
                rows.append((what, fmt_time(wall), fmt_time(cpu), refname, refv, ratio))

    # 3. The space build.
    b, why = bench.get("BM_BuildSpace_BandaiWalks/samples:2000")
    iso35, _ = bench.get("BM_Isomap/set:0")
    what = "Space build in-process, 35 walks, --samples 2000 (build_space)"
    if b:
        wall = Bench.seconds(b, "real_time")
        stages = (f"{fmt_time(wall)}: preprocess {b['preprocess_s']:.2f} s, ISOMAP {b['isomap_clips_s']:.3f} s, "
                  f"resample {b['resample_s']:.2f} s, re-embed {b['reembed_s']:.2f} s; {int(b['samples'])} samples")
        rows.append((what, stages, fmt_time(Bench.seconds(b, "cpu_time")), "5 s budget", "5.00 s",
                     fmt_ratio(BUILD_BUDGET_S / wall)))
        if iso35:
            rows.append(("Space build ÷ ISOMAP of the 35 clips alone", fmt_time(wall), "",
                         "ISOMAP n=35 (above)", fmt_time(Bench.seconds(iso35, "real_time")),
                         f"build = {wall / Bench.seconds(iso35, 'real_time'):.0f}× the ISOMAP alone"))
    else:
        skipped(what, why, "5 s budget")
    b35, _ = bench.get("BM_BuildSpace_BandaiWalks/samples:35")
    if b35:
        wall = Bench.seconds(b35, "real_time")
        rows.append(("Space build in-process, 35 walks, no resampling (--samples 35)",
                     f"{fmt_time(wall)}: preprocess {b35['preprocess_s']:.3f} s, ISOMAP {b35['isomap_clips_s']:.4f} s",
                     fmt_time(Bench.seconds(b35, "cpu_time")), "5 s budget", "5.00 s", fmt_ratio(BUILD_BUDGET_S / wall)))
    what = "`manimo build` command, 35 walks, --samples 2000 (read + build + save)"
    if cli and cli.get("runs") and all(r["exit"] == 0 for r in cli["runs"]):
        walls = sorted(r["wall_s"] for r in cli["runs"])
        cpus = sorted(r["cpu_s"] for r in cli["runs"])
        med_w, med_c = walls[len(walls) // 2], cpus[len(cpus) // 2]
        s = cli.get("summary") or {}
        mine = f"{fmt_time(med_w)} median of {len(walls)} (min {fmt_time(walls[0])}); {s.get('samples', '?')} samples"
        rows.append((what, mine, fmt_time(med_c), "5 s budget", "5.00 s", fmt_ratio(BUILD_BUDGET_S / med_w)))
        if "peak_rss_mb" in cli:
            peak = cli["peak_rss_mb"]
            rows.append(("`manimo build`, the same runs: CPU time and peak memory (issue 12's line)",
                         f"CPU {fmt_time(med_c)} (median), peak resident memory {peak:.0f} MB", fmt_time(med_c),
                         "1.0 s of CPU and 150 MB", "1.00 s, 150 MB",
                         f"{fmt_ratio(BUILD_CPU_BUDGET_S / med_c)} (CPU), {BUILD_MEMORY_BUDGET_MB / peak:.2f}× (memory)"))
    else:
        why = (cli or {}).get("skipped") or ("failed: " + " / ".join((cli or {}).get("stderr_tail", [])) if cli else "not run")
        skipped(what, why, "5 s budget")

    # The editor's start-up: demo spaces built, or opened from their files (budget: < 2 s).
    b, why = bench.get("BM_BuildDemoSpaces")
    what = "Demo spaces built at start-up (grab + walk + step-over, 600 samples each, sequential)"
    if b:
        wall = Bench.seconds(b, "real_time")
        rows.append((what, f"{fmt_time(wall)}: grab {b['grab_s']:.2f} s, walk {b['walk_s']:.2f} s, "
                           f"step-over {b['step_over_s']:.2f} s", fmt_time(Bench.seconds(b, "cpu_time")),
                     "2 s start-up budget", "2.00 s", fmt_ratio(STARTUP_BUDGET_S / wall)))
    else:
        skipped(what, why, "2 s start-up budget")
    for name, what in [("BM_LoadSpace_Demo", "Demo spaces opened from their files (decode_space, all three)"),
                       ("BM_LoadSpace_BandaiWalks2000", "Bandai walk space opened from its file (decode_space)")]:
        b, why = bench.get(name)
        if not b:
            skipped(what, why, "2 s start-up budget")
            continue
        wall = Bench.seconds(b, "real_time")
        rows.append((what, f"{fmt_time(wall)} ({b['file_MB']:.1f} MB)", fmt_time(Bench.seconds(b, "cpu_time")),
                     "2 s start-up budget", "2.00 s", fmt_ratio(STARTUP_BUDGET_S / wall)))

    # 4. Synthesis latency.
    for name, what in [("BM_Synthesis_DemoGrabs", "Synthesis per click/drag frame, demo grabs"),
                       ("BM_Synthesis_DemoWalks", "Synthesis per click/drag frame, demo walks"),
                       ("BM_Synthesis_BandaiWalks2000", "Synthesis per click/drag frame, Bandai walk space")] + [
                          (f"BM_Synthesis_GrabsBySamples/samples:{n}", f"Synthesis, demo grabs built with --samples {n}")
                          for n in (9, 1000, 3000)]:
        b, why = bench.get(name)
        if not b:
            skipped(what, why, "16.7 ms frame (60 fps)")
            continue
        median = f"median {b['p50_us']:.0f} µs, " if "p50_us" in b else ""
        mine = (f"{median}p95 {b['p95_us']:.0f} µs, mean {b['mean_us']:.0f} µs "
                f"({int(b['samples'])} samples, {int(b['frames'])} frames)")
        rows.append((what, mine, fmt_time(Bench.seconds(b, "cpu_time")),
                     "50 µs a call (issue 12); the 16.7 ms frame (60 fps)", f"{SYNTHESIS_BUDGET_US:.0f} µs",
                     fmt_ratio(SYNTHESIS_BUDGET_US / b["mean_us"],
                               SYNTHESIS_BUDGET_US * 1e-6 / Bench.seconds(b, "cpu_time")) + " (mean); "
                     + fmt_ratio(FRAME_BUDGET_MS * 1e3 / b["p95_us"]) + " of the frame (p95)"))

    # 4b. `project` and `synth` end to end after start-up (read, decode, work, write), beside
    # the old path measured in the same run; ratio = old / new.
    for new_name, old_name, what, old_what, budget in [
        ("BM_ProjectClip_BandaiWalks2000/stored:2", "BM_ProjectClip_BandaiWalks2000/stored:0",
         "`project` of one clip, Bandai walk space, as the command does it: stored projection terms, "
         "then the point refined to where synthesis is nearest the clip",
         "re-running its ISOMAP (space files of versions 1-3), no refinement", 0.050),
        ("BM_ProjectClip_BandaiWalks2000/stored:1", "BM_ProjectClip_BandaiWalks2000/stored:0",
         "`project --no-refine` of one clip, Bandai walk space: stored projection terms, samples replayed on demand",
         "re-running its ISOMAP (space files of versions 1-3)", 0.050),
        ("BM_SynthEndToEnd_BandaiWalks2000/on_demand:1", "BM_SynthEndToEnd_BandaiWalks2000/on_demand:0",
         "`synth` end to end, Bandai walk space: the blended samples replayed on demand",
         "replaying every dense sample on load", 0.100)]:
        new, why = bench.get(new_name)
        old, _ = bench.get(old_name)
        if not new:
            skipped(what, why, old_what)
            continue
        wall, cpu = Bench.seconds(new, "real_time"), Bench.seconds(new, "cpu_time")
        mine = f"{fmt_time(wall)} (budget {fmt_time(budget)})"
        if "compared" in new:
            mine += f", {int(new['compared'])} dense samples compared"
        if old:
            old_wall, old_cpu = Bench.seconds(old, "real_time"), Bench.seconds(old, "cpu_time")
            rows.append((what, mine, fmt_time(cpu), old_what, fmt_time(old_wall),
                         fmt_ratio(old_wall / wall, old_cpu / cpu if cpu > 0 else None)))
        else:
            rows.append((what, mine, fmt_time(cpu), old_what, "-", "-"))
    # 4c. Live re-embedding: from a slider change to the new plot, through the editor's path.
    for space, label in [("DemoWalks500", "demo walks"), ("BandaiWalks500", "35 Bandai walks")]:
        for arg, slider in [(0, "k"), (1, "lambda"), (2, "N")]:
            b, why = bench.get(f"BM_LiveRebuild_{space}/slider:{arg}")
            what = f"Live re-embedding, {label} built with --samples 500: {slider} slider change to new plot"
            if not b:
                skipped(what, why, "100 ms budget")
                continue
            mine = (f"mean {b['mean_ms']:.1f} ms, p95 {b['p95_ms']:.1f} ms ({int(b['samples'])} samples; "
                    f"the first change also prepares: {b['prepare_ms']:.0f} ms)")
            cpu = Bench.seconds(b, "cpu_time")
            rows.append((what, mine, fmt_time(cpu), "100 ms budget (a full build of it)",
                         f"100 ms ({b['full_build_s']:.2f} s)",
                         fmt_ratio(LIVE_BUDGET_S * 1e3 / b["p95_ms"], LIVE_BUDGET_S / cpu if cpu > 0 else None)
                         + " (p95)"))

    agree, why = bench.get("BM_ProjectAgreement_BandaiWalks2000")
    what = "`project`: stored terms against re-running ISOMAP, leave-one-out walks (distance / extent)"
    if agree:
        rows.append((what, f"max {agree['max_rel_diff']:.1e}, mean {agree['mean_rel_diff']:.1e} "
                           f"({int(agree['clips'])} clips; {100 * agree['compared_share']:.1f} % of the dense "
                           f"samples compared)", "", "the same projection", "0", "-"))
    else:
        skipped(what, why, "the same projection")

    # 6. ISOMAP on swiss rolls (`manimo embed --from-distances`) beside scikit-learn.
    rows.extend(swiss_rows(load_json(os.path.join(d, "swiss_roll.json"))))

    # 5. Editor frame time, idle and while a space builds on the worker.
    machine = load_json(os.path.join(d, "machine.json")) or {}
    for name, what in (("editor_frames.txt", "Editor frame (`manimo --bench-frames`), Xvfb 1280x800, "
                                             "Mesa software GL, 5000 plot points, 2 skeletons"),
                       ("editor_frames_step.txt", "Editor frame rendering the 3D view every frame "
                                                  "(`--bench-step 0.0166667`, window 1280x720: issue 12's "
                                                  "5 ms CPU line)"),
                       ("editor_frames_build.txt", "Editor frame while a space builds "
                                                   "(`manimo --bench-frames --bench-build`: demo grabs, "
                                                   "600 samples, on the worker)")):
        try:
            with open(os.path.join(d, name)) as f:
                text = f.read()
        except OSError:
            text = "skipped: not run"
        runs = re.findall(r"frames=(\d+) mean_ms=([\d.]+) p95_ms=([\d.]+) fps=([\d.]+)(?: cpu_ms=([\d.]+))?",
                          text)
        if machine.get("editor"):
            what += f" (binary {machine['editor']})"
        if runs:
            runs.sort(key=lambda r: float(r[1]))
            frames, mean_ms, p95_ms, fps, cpu = runs[len(runs) // 2]  # the median run by mean frame time
            of = f", median of {len(runs)} runs" if len(runs) > 1 else ""
            mine = (f"mean {float(mean_ms):.2f} ms, p95 {float(p95_ms):.2f} ms, {float(fps):.1f} fps "
                    f"({frames} frames{of})")
            cpu_text = f"{float(cpu):.2f} ms/frame" if cpu else ""
            if name == "editor_frames_step.txt":
                rows.append((what, mine, cpu_text, "5 ms of CPU a frame", f"{FRAME_CPU_BUDGET_MS:.1f} ms",
                             fmt_ratio(FRAME_CPU_BUDGET_MS / float(cpu)) + " (CPU)" if cpu else "-"))
            else:
                rows.append((what, mine, cpu_text, "60 fps", f"{FRAME_BUDGET_MS:.1f} ms",
                             fmt_ratio(float(fps) / 60.0, FRAME_BUDGET_MS / float(cpu) if cpu else None)))
        else:
            skipped(what, text.strip().splitlines()[-1] if text.strip() else "no output", "60 fps")
    return rows


def swiss_rows(sw):
    ref = "scikit-learn Isomap(metric='precomputed').fit_transform, same matrix"
    if not sw or not sw.get("sizes"):
        return [("ISOMAP, swiss roll (`manimo embed --from-distances`)", "skipped: not run", "", ref, "", "")]
    rows = []
    k = sw.get("neighbors")
    for r in sw["sizes"]:
        st = r["manimo_stages"]
        mine = (f"{fmt_time(r['manimo_isomap_wall_s'])}: graph {fmt_time(st['graph'])}, geodesic "
                f"{fmt_time(st['geodesic'])}, MDS {fmt_time(st['mds'])}; whole command "
                f"{fmt_time(r['manimo_command_wall_s'])}; Procrustes {r['procrustes']:.1e}")
        rows.append((f"ISOMAP, swiss roll n={r['n']} (k={k}, d=2)", mine, fmt_time(r["manimo_isomap_cpu_s"]), ref,
                     f"{fmt_time(r['sklearn_wall_s'])} (CPU {fmt_time(r['sklearn_cpu_s'])})",
                     fmt_ratio(r["ratio_isomap_wall"], r["ratio_isomap_cpu"])))
    if sw.get("exponent_manimo") is not None and sw.get("exponent_sklearn") is not None:
        ns = ", ".join(str(r["n"]) for r in sw["sizes"])
        rows.append((f"ISOMAP cost exponent (CPU time ~ n^e over n = {ns})", f"e = {sw['exponent_manimo']:.2f}", "",
                     "scikit-learn", f"e = {sw['exponent_sklearn']:.2f}", ""))
    lv = sw.get("landmarks_vs_exact")
    if lv:
        rows.append((f"Landmark ISOMAP, swiss roll n={lv['n']}, M={lv['landmarks']} (`--landmarks`)",
                     f"{fmt_time(lv['command_wall_s'])} whole command; Procrustes vs exact ISOMAP "
                     f"{lv['procrustes_vs_exact']:.2e}", fmt_time(lv["command_cpu_s"]), "exact ISOMAP, same n (above)",
                     "", ""))
    ll = sw.get("landmarks_large")
    if ll:
        rows.append((f"Landmark ISOMAP, swiss roll n={ll['n']} points, M={ll['landmarks']} (`--from-points`)",
                     f"{fmt_time(ll['command_wall_s'])} whole command (graph {fmt_time(ll['stages']['graph'])}, "
                     f"geodesic {fmt_time(ll['stages']['geodesic'])}, MDS {fmt_time(ll['stages']['mds'])}); "
                     f"Procrustes vs the unrolled sheet {ll['procrustes_vs_unrolled']:.3f}",
                     fmt_time(ll["command_cpu_s"]), "5 s budget", "5.00 s",
                     fmt_ratio(5.0 / ll["command_wall_s"], 5.0 / ll["command_cpu_s"])))
    return rows


def table(d):
    machine = load_json(os.path.join(d, "machine.json")) or {}
    ref = load_json(os.path.join(d, "reference.json")) or {}
    lines = []
    if machine:
        lines.append(f"Run {machine.get('date', '?')} on {machine.get('cpu', '?')}, {machine.get('cores', '?')} cores; "
                     f"load average {machine.get('load_before', '?')} before, {machine.get('load_after', '?')} after; "
                     f"commit {machine.get('commit', '?')}.")
    if ref.get("sklearn"):
        lines.append(f"References: Python {ref['python']}, NumPy {ref['numpy']}, SciPy {ref['scipy']}, "
                     f"scikit-learn {ref['sklearn']}, BLAS {', '.join(ref.get('blas') or ['?'])}.")
    lines.append("")
    lines.append("| Measurement | Manimo (wall) | Manimo CPU | Reference | Reference value | Ratio (× better) |")
    lines.append("|---|---|---|---|---|---|")
    for r in rows_for(d):
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in r) + " |")
    return "\n".join(lines) + "\n"


def update_doc(path, text):
    with open(path) as f:
        doc = f.read()
    if BEGIN not in doc or END not in doc:
        raise SystemExit(f"{path}: no {BEGIN} ... {END} markers to replace")
    head, rest = doc.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(head + BEGIN + "\n" + text + END + tail)
    os.replace(tmp, path)  # atomic: never half a file


def self_test():
    with tempfile.TemporaryDirectory() as d:
        bench = {"benchmarks": [
            {"name": "BM_BvhParse_Manimo/process_time/real_time_median", "run_name": "BM_BvhParse_Manimo/process_time/real_time",
             "run_type": "aggregate", "aggregate_name": "median", "real_time": 100.0, "cpu_time": 50.0,
             "time_unit": "ms", "bytes_per_second": 2e8, "frames_per_s": 1e5},
            {"name": "BM_BvhParse_NaiveIostream/process_time/real_time_median",
             "run_name": "BM_BvhParse_NaiveIostream/process_time/real_time", "run_type": "aggregate",
             "aggregate_name": "median", "real_time": 400.0, "cpu_time": 100.0, "time_unit": "ms",
             "bytes_per_second": 5e7, "frames_per_s": 2.5e4},
            {"name": "BM_Isomap/set:0/process_time/real_time", "run_name": "BM_Isomap/set:0/process_time/real_time",
             "run_type": "iteration", "real_time": 1.0, "cpu_time": 1.0, "time_unit": "ms", "n": 35, "k": 6},
            {"name": "BM_LiveRebuild_DemoWalks500/slider:0/iterations:20/process_time/manual_time",
             "run_type": "iteration", "real_time": 40.0, "cpu_time": 42.0, "time_unit": "ms", "mean_ms": 40.0,
             "p95_ms": 50.0, "samples": 516, "prepare_ms": 150.0, "full_build_s": 0.4},
            {"name": "BM_Synthesis_DemoGrabs/process_time/real_time", "run_type": "iteration",
             "error_occurred": True, "error_message": "SKIPPED: data absent"}]}
        with open(os.path.join(d, "manimo_bench.json"), "w") as f:
            json.dump(bench, f)
        with open(os.path.join(d, "reference.json"), "w") as f:
            json.dump({"sizes": {"n35": {"sklearn_isomap": {"wall_s": 0.002, "cpu_s": 0.003}}}}, f)
        with open(os.path.join(d, "editor_frames.txt"), "w") as f:
            f.write("frames=300 mean_ms=20.00 p95_ms=30.00 fps=50.0 cpu_ms=5.0\n"
                    "frames=300 mean_ms=10.00 p95_ms=12.00 fps=100.0 cpu_ms=8.0\nother line\n"
                    "frames=300 mean_ms=5.00 p95_ms=6.00 fps=200.0 cpu_ms=4.0\n")
        t = table(d)
        expect = ["4.00× (CPU 2.00×)", "200.0 MB/s", "2.00× (CPU 3.00×)", "| SKIPPED: data absent |",
                  "mean 10.00 ms, p95 12.00 ms, 100.0 fps (300 frames, median of 3 runs)",
                  "1.67× (CPU 2.08×)", "mean 40.0 ms, p95 50.0 ms (516 samples", "2.00× (CPU 2.38×) (p95)"]
        missing = [e for e in expect if e not in t]
        if missing:
            print(t)
            print("self-test: missing " + repr(missing))
            return 1
        doc = os.path.join(d, "doc.md")
        with open(doc, "w") as f:
            f.write(f"intro\n{BEGIN}\nold\n{END}\nafter\n")
        update_doc(doc, "new\n")
        with open(doc) as f:
            if f.read() != f"intro\n{BEGIN}\nnew\n{END}\nafter\n":
                print("self-test: update_doc")
                return 1
    print("bench_table self-test ok")
    return 0


def main():
    args = sys.argv[1:]
    if args == ["--self-test"]:
        return self_test()
    if not args or (len(args) not in (1, 3)) or (len(args) == 3 and args[1] != "--update-doc"):
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    text = table(args[0])
    print(text, end="")
    if len(args) == 3:
        update_doc(args[2], text)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The hostile-input audit of docs/RELIABILITY.md, run against a release `manimo`.

Usage: python3 scripts/audit_inputs.py MANIMO BAD_BVH_DIR WORK_DIR [EXTRA_DIR...]

Runs MANIMO on: the malformed BVH files of the test suite (BAD_BVH_DIR, written by
test_bvh_errors with MANIMO_BAD_BVH_DIR set) and the repo's BVH fixtures and seeds; crafted
space files that change every field of a small real space (every scalar and count, the first
and last element of every list; the checksum rewritten to match, so the field checks are
what answers), truncations, decompression bombs; names and paths that are not UTF-8; absurd
arguments of every subcommand. EXTRA_DIRs (e.g. a fuzzer's working corpus) add their files
as BVH or space inputs by their first bytes.

Each run must: end without a signal, with exit code 0, 1 or 2; peak RSS < 1 GB (the
rusage of the child, what /usr/bin/time -f %M reports); user + system CPU < 2 s and wall
< 2 s (wall alone is only reported when the machine is loaded, see --wall); no
"internal error", stdout valid UTF-8, and no NAME.tmp-XXXXXX left behind. Prints one line
per failure and a summary with the worst time and RSS; exits 1 on any failure.
"""
import os
import resource
import shutil
import signal
import struct
import subprocess
import sys
import time

RSS_LIMIT_KB = 1024 * 1024
CPU_LIMIT_S = 2.0
WALL_LIMIT_S = 2.0
KILL_AFTER_S = 60.0

manimo, bad_bvh_dir, work = sys.argv[1], sys.argv[2], sys.argv[3]
extra_dirs = sys.argv[4:]
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
work = os.path.abspath(work)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
wb = os.fsencode(work)  # paths are bytes throughout: some are not UTF-8

runs = []  # (label, wall, cpu, rss_kb, code)
failures = []
strict_wall = os.environ.get("MANIMO_AUDIT_STRICT_WALL", "") == "1"


class _Wait4Popen(subprocess.Popen):
    """Popen that keeps the rusage of the child it waits for (os.wait4)."""
    last_rusage = None

    def _try_wait(self, wait_flags):
        try:
            pid, sts, ru = os.wait4(self.pid, wait_flags)
        except ChildProcessError:
            return (self.pid, 0)
        if pid == self.pid:
            _Wait4Popen.last_rusage = ru
        return (pid, sts)


def temporaries(d):
    found = []
    for dirpath, _, files in os.walk(d):
        found += [os.path.join(dirpath, f) for f in files if b".tmp-" in f]
    return found


def run(label, args, limits=True):
    """Runs manimo ARGS (a list of str or bytes); returns (code, stdout, stderr)."""
    argv = [os.fsencode(manimo)] + [a if isinstance(a, bytes) else a.encode() for a in args]
    start = time.monotonic()
    p = _Wait4Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, cwd=work)
    try:
        out, err = p.communicate(timeout=KILL_AFTER_S)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
        failures.append(f"{label}: still running after {KILL_AFTER_S:.0f} s (killed)")
    wall = time.monotonic() - start
    code = p.returncode
    ru = _Wait4Popen.last_rusage  # the child's own: CPU of all its threads, peak RSS in KB
    cpu, rss = ru.ru_utime + ru.ru_stime, ru.ru_maxrss
    if limits:  # setup runs (the demo library, the base space) are not audited inputs
        runs.append((label, wall, cpu, rss, code))
        if len(runs) % 500 == 0:
            print(f"audit: {len(runs)} runs, {len(failures)} failures", file=sys.stderr, flush=True)
    problems = []
    if code < 0:
        problems.append(f"killed by signal {signal.Signals(-code).name}")
    elif code not in (0, 1, 2):
        problems.append(f"exit code {code}")
    if limits and rss >= RSS_LIMIT_KB:
        problems.append(f"peak RSS {rss / 1024:.0f} MB")
    if limits and cpu >= CPU_LIMIT_S:
        problems.append(f"{cpu:.2f} s CPU")
    if limits and strict_wall and wall >= WALL_LIMIT_S:
        problems.append(f"{wall:.2f} s wall")
    if b"internal error" in err:
        problems.append("internal error: " + err.decode(errors="replace").strip()[:200])
    try:
        out.decode("utf-8")
    except UnicodeDecodeError:
        problems.append("stdout is not valid UTF-8")
    if code != 0 and err.strip() == b"":
        problems.append("failed without a message")
    left = temporaries(wb)
    if left:
        problems.append(f"temporary files left: {left[:3]}")
        for f in left:
            os.unlink(f)
    if problems:
        failures.append(f"{label}: " + "; ".join(problems) + " | " +
                        err.decode(errors="replace").strip().replace("\n", " / ")[:300])
    return code, out, err


def expect_ok(label, args):
    code, out, err = run(label, args, limits=False)
    if code != 0:
        failures.append(f"{label}: expected success, got {code}: " +
                        err.decode(errors="replace").strip()[:300])
    return out


# --- Inputs: a small real space built by this binary from its demo grabs.
demo = os.path.join(wb, b"demo")
expect_ok("generate-demo", [b"generate-demo", demo])
grab_dir = os.path.join(demo, b"grab")
grabs = sorted(os.path.join(grab_dir, f) for f in os.listdir(grab_dir) if f.endswith(b".bvh"))
assert len(grabs) >= 4, grabs
space = os.path.join(wb, b"small.space")
expect_ok("build small", [b"build"] + grabs[:5] +
          [b"-o", space, b"--samples", b"40", b"--frames", b"12"])

# --- 1. Malformed BVH: each file alone through info and convert, all at once through build,
# project and embed (which list every bad one).
bad_bvh = sorted(os.path.join(os.fsencode(bad_bvh_dir), f) for f in os.listdir(os.fsencode(bad_bvh_dir)))
fixtures = [os.path.join(root, "tests/fixtures", f) for f in ("chain.bvh", "quirks.bvh")]
seeds = [os.path.join(root, "tests/fuzz/corpus/bvh", f)
         for f in sorted(os.listdir(os.path.join(root, "tests/fuzz/corpus/bvh")))]
interop = os.path.join(root, "tests/fixtures/interop")
for f in bad_bvh + [os.fsencode(f) for f in fixtures + seeds]:
    name = os.path.basename(f).decode(errors="replace")
    run(f"info {name}", [b"info", f])
    run(f"convert {name}", [b"convert", f, os.path.join(wb, b"converted.bvh")])
    run(f"quantities {name}", [b"quantities", f])
run("build (all malformed)", [b"build"] + bad_bvh + [b"-o", os.path.join(wb, b"bad.space")])
run("project (all malformed)", [b"project", space] + bad_bvh)
run("embed (all malformed)", [b"embed"] + bad_bvh)
# Truncated and byte-flipped copies of the other formats' fixtures (assimp and tinygltf).
for f in sorted(os.listdir(interop)):
    if f.endswith(".md"):
        continue
    data = open(os.path.join(interop, f), "rb").read()
    for cut in (0, 16, len(data) // 3, len(data) - 1):
        path = os.path.join(wb, f"cut{cut}_{f}".encode())
        open(path, "wb").write(data[:cut])
        run(f"info {f} cut at {cut}", [b"info", path])
        run(f"project {f} cut at {cut}", [b"project", space, path])
        os.unlink(path)
    for pos in (len(data) // 7, len(data) // 2, len(data) * 5 // 6):
        flipped = bytearray(data)
        for k in range(pos, min(pos + 64, len(data))):
            flipped[k] ^= 0xFF
        path = os.path.join(wb, f"flip{pos}_{f}".encode())
        open(path, "wb").write(bytes(flipped))
        run(f"info {f} flipped at {pos}", [b"info", path])
        os.unlink(path)
# Not files: a directory, an empty file, /dev/null, a huge claim at the end of a file.
for special in (wb, b"/dev/null", b"/nonexistent/x.bvh", b""):
    run(f"info {special!r}", [b"info", special])
    run(f"build {special!r}", [b"build", special, b"-o", os.path.join(wb, b"s.space")])

# --- 2. Crafted space files: decode the small space into its fields, change each, re-encode
# with a matching checksum.
FNV_SEED, FNV_PRIME = 1469598103934665603, 1099511628211


def fnv1a64(data):
    h = FNV_SEED
    for b in data:
        h = ((h ^ b) * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


def with_header(payload, version=1, size=None, checksum=None):
    return (b"MANIMO-SPACE" + struct.pack("<I", version) +
            struct.pack("<Q", len(payload) if size is None else size) +
            struct.pack("<Q", fnv1a64(payload) if checksum is None else checksum) + payload)


class Fields:
    """The payload as a flat list of [name, struct format, value] in file order."""

    def __init__(self, payload):
        self.items = []
        self.data, self.pos = payload, 0

    def take(self, name, fmt):
        (v,) = struct.unpack_from("<" + fmt, self.data, self.pos)
        self.pos += struct.calcsize(fmt)
        self.items.append([name, fmt, v])
        return v

    def text(self, name):
        n = self.take(name + ".size", "I")
        self.items.append([name, f"{n}s", self.data[self.pos:self.pos + n]])
        self.pos += n

    def vec3(self, name):
        for a in "xyz":
            self.take(f"{name}.{a}", "d")

    def matrix(self, name):
        rows, cols = self.take(name + ".rows", "I"), self.take(name + ".cols", "I")
        for i in range(rows * cols):
            self.take(f"{name}[{i}]", "d")

    def doubles(self, name):
        for i in range(self.take(name + ".size", "I")):
            self.take(f"{name}[{i}]", "d")


def parse_space(file_bytes):
    version = struct.unpack_from("<I", file_bytes, 12)[0]
    f = Fields(file_bytes[32:])
    for name, fmt in [("dims", "i"), ("neighbors", "i"), ("epsilon", "d"), ("samples", "i"),
                      ("lambda", "d"), ("time_limit", "d"), ("param_frames", "i"),
                      ("cycle", "B"), ("seed", "Q"), ("passes", "i"), ("frame_time", "d")]:
        f.take(name, fmt)
    frames = f.take("frames", "i")
    f.take("body_root", "i")
    f.vec3("body_forward")
    f.take("reference", "i")
    f.take("cyclic", "B")
    f.take("neighbors_used", "i")
    joints = f.take("joints", "I")
    for j in range(joints):
        f.text(f"joint{j}.name")
        f.take(f"joint{j}.parent", "i")
        f.vec3(f"joint{j}.offset")
        for c in range(f.take(f"joint{j}.channels", "I")):
            f.take(f"joint{j}.channel{c}", "B")
        f.take(f"joint{j}.end_site", "B")
        f.text(f"joint{j}.end_name")
        f.vec3(f"joint{j}.end_offset")
    clips = f.take("clips", "I")
    for c in range(clips):
        for s in ("name", "file", "label"):
            f.text(f"clip{c}.{s}")
        for s in ("source_frames", "cycle_begin", "cycle_end"):
            f.take(f"clip{c}.{s}", "i")
        f.doubles(f"clip{c}.warp")
        if version >= 3:
            f.take(f"clip{c}.frame_time", "d")
        for i in range(frames * joints * 7):
            f.take(f"clip{c}.motion[{i}]", "d")
    for r in range(f.take("recipes", "I")):
        for k in range(f.take(f"recipe{r}.sources", "I")):
            f.take(f"recipe{r}.source{k}", "i")
            f.take(f"recipe{r}.weight{k}", "d")
    for m in ("coords", "clip_coords", "resample_coords"):
        f.matrix(m)
    f.doubles("residual_variance")
    f.doubles("clip_residual_variance")
    for n in range(f.take("notes", "I")):
        f.text(f"note{n}")
    if version >= 2:
        f.take("up", "B")
        f.take("unit", "B")
    if version >= 3:
        f.take("placed_samples", "i")
    if version >= 4:  # the projection terms (core/space/space_file.h)
        n = f.take("projection.samples", "i")
        if n:
            for i in range(n):
                for e in range(f.take(f"projection.node{i}.edges", "I")):
                    f.take(f"projection.node{i}.edge{e}.to", "i")
                    f.take(f"projection.node{i}.edge{e}.weight", "d")
            f.doubles("projection.mean_sq_geodesic")
            f.matrix("projection.axis_weights")
            f.doubles("projection.offset")
            pivots = f.take("projection.pivots", "I")
            for p in range(pivots):
                f.take(f"projection.pivot{p}", "i")
            for k in range(pivots * n):
                f.take(f"projection.pivot_distances[{k}]", "d")
    if version >= 5:  # the kept effector's joint name ("" for none)
        f.text("keep_effector")
    assert f.pos == len(f.data), (f.pos, len(f.data))
    return version, f.items


def encode(items):
    out = bytearray()
    for _, fmt, v in items:
        out += v if fmt.endswith("s") else struct.pack("<" + fmt, v)
    return bytes(out)


base_bytes = open(space, "rb").read()
version, items = parse_space(base_bytes)
assert with_header(encode(items), version) == base_bytes, "the audit's space model is wrong"

VARIANTS = {
    "i": [0, -1, 1, 2, 7, 2**31 - 1, -2**31],
    "I": [0, 1, 2, 2**31, 2**32 - 1],
    "Q": [0, 2**64 - 1],
    "B": [0, 1, 2, 255],
    "d": [float("nan"), float("inf"), -float("inf"), 1e308, -1e308, 0.0, 5e-324, 1e9],
}


def last_of(prefix):
    return max(int(n[len(prefix):].split(".")[0]) for n, _, _ in items
               if n.startswith(prefix) and n[len(prefix)].isdigit())


# Of the repeated records, the first, second and last joint, the first and last clip and
# recipe: a field is checked the same way in every record.
kept_records = {"joint": {0, 1, last_of("joint")}, "clip": {0, last_of("clip")},
                "recipe": {0, last_of("recipe")}}
if any(n.startswith("projection.node") for n, _, _ in items):
    kept_records["projection.node"] = {0, last_of("projection.node")}
    kept_records["projection.pivot"] = {0, last_of("projection.pivot")}


def interesting(index, name):
    """Every scalar, count and text (of the kept records); of a list, its ends."""
    for record, kept in kept_records.items():
        if name.startswith(record) and name[len(record)].isdigit():
            if int(name[len(record):].split(".")[0]) not in kept:
                return False
    if "[" not in name:
        return True
    prefix = name.split("[")[0]
    before = items[index - 1][0].split("[")[0] if index > 0 else ""
    after = items[index + 1][0].split("[")[0] if index + 1 < len(items) else ""
    return before != prefix or after != prefix


crafted_dir = os.path.join(wb, b"crafted")
os.makedirs(crafted_dir)
clip_for_project = grabs[6]
crafted = 0
accepted = 0


def try_space(label, file_bytes):
    global crafted, accepted
    crafted += 1
    path = os.path.join(crafted_dir, b"c.space")
    open(path, "wb").write(file_bytes)
    code, out, _ = run(f"info [{label}]", [b"info", path])
    if code == 0:  # decoded: what the other commands do with the (odd but valid) space
        accepted += 1
        run(f"synth [{label}]", [b"synth", path, b"--at", b"0,0", b"-o",
                                  os.path.join(crafted_dir, b"out.bvh")])
        run(f"project [{label}]", [b"project", path, clip_for_project])
        run(f"quantities [{label}]", [b"quantities", path, b"--at", b"0,0"])
        run(f"strip [{label}]", [b"strip", path, b"--from", b"0,0", b"--to", b"1,1",
                                  b"--count", b"3", b"-o", os.path.join(crafted_dir, b"strip")])


for i, (name, fmt, value) in enumerate(items):
    if not interesting(i, name):
        continue
    if fmt.endswith("s"):
        changes = [b"", value + b"\xff\xfe\xe9", b"a\nb\x00c\x1b[31m", b"\xc0\x80" * 40]
        for new in changes:
            changed = [list(x) for x in items]
            changed[i] = [name, f"{len(new)}s", new]
            changed[i - 1][2] = len(new)  # the size field before it
            try_space(f"{name}={new[:12]!r}", with_header(encode(changed), version))
        continue
    for new in VARIANTS[fmt]:
        if new == value or (isinstance(new, float) and new != new and value != value):
            continue
        changed = [list(x) for x in items]
        changed[i][2] = new
        try_space(f"{name}={new}", with_header(encode(changed), version))
# The header and the payload's length.
payload = encode(items)
for label, data in [
    ("version 0", with_header(payload, 0)), ("version 3", with_header(payload, 3)),
    ("version 2 without convention", with_header(payload, 2)),
    ("size too small", with_header(payload, size=len(payload) - 1)),
    ("size 2^64-1", with_header(payload, size=2**64 - 1)),
    ("bad checksum", with_header(payload, checksum=12345)),
    ("magic only", b"MANIMO-SPACE"), ("empty", b""),
    ("trailing byte", with_header(payload + b"\0")),
]:
    try_space(label, data)
for cut in sorted({1, 7, 64, 300, len(payload) // 2, len(payload) - 8, len(payload) - 1}):
    try_space(f"payload cut to {cut} bytes", with_header(payload[:cut]))
    try_space(f"file cut to {32 + cut} bytes", with_header(payload)[:32 + cut])

# Decompression bombs: one long clip, many copy recipes. The clip's motion is repeated
# in time to FRAMES frames; the space is rebuilt around it with RECIPES samples that copy it.


def bomb(frames, recipes):
    names = [x[0] for x in items]
    joints = next(v for n, _, v in items if n == "joints")
    old_frames = next(v for n, _, v in items if n == "frames")
    clip_motion = [v for n, _, v in items if n.startswith("clip0.motion[")]
    rot = clip_motion[:old_frames * joints * 4]
    tra = clip_motion[old_frames * joints * 4:]
    rot_new = [rot[(f % old_frames) * joints * 4 + k] for f in range(frames) for k in range(joints * 4)]
    tra_new = [tra[(f % old_frames) * joints * 3 + k] for f in range(frames) for k in range(joints * 3)]
    out = []
    i = 0
    while i < len(items):
        n, fmt, v = items[i]
        if n == "frames":
            out.append([n, fmt, frames])
        elif n == "clips":
            out.append([n, fmt, 1])
        elif n.startswith("clip") and not n.startswith("clip0.") and not n.startswith("clip_"):
            pass  # other clips dropped
        elif n == "clip0.motion[0]":
            out += [["m", "d", x] for x in rot_new + tra_new]
            while i + 1 < len(items) and items[i + 1][0].startswith("clip0.motion["):
                i += 1
        elif n == "recipes":
            out.append([n, fmt, recipes])
            for _ in range(recipes):
                out += [["k", "I", 1], ["s", "i", 0], ["w", "d", 1.0]]
            while i + 1 < len(items) and items[i + 1][0].startswith("recipe"):
                i += 1
        elif n in ("coords.rows", "resample_coords.rows"):
            m = n.split(".")[0]
            cols = next(v for nn, _, v in items if nn == m + ".cols")
            out += [[n, "I", 1 + recipes], [m + ".cols", "I", cols]]
            out += [["c", "d", float(r) + 0.5 * c] for r in range(1 + recipes) for c in range(cols)]
            i += 1
            while i + 1 < len(items) and items[i + 1][0].startswith(m + "["):
                i += 1
        elif n == "clip_coords.rows":
            cols = next(v for nn, _, v in items if nn == "clip_coords.cols")
            out += [[n, "I", 1], ["clip_coords.cols", "I", cols]] + [["c", "d", 0.0]] * cols
            i += 1
            while i + 1 < len(items) and items[i + 1][0].startswith("clip_coords["):
                i += 1
        elif n == "projection.samples" and v:
            # Terms for the bomb's samples: a chain graph, zero axes, one pivot (clip 0).
            embedded = 1 + recipes - next(x for nn, _, x in items if nn == "placed_samples")
            dims = next(x for nn, _, x in items if nn == "coords.cols")
            out.append([n, fmt, embedded])
            for k in range(embedded):
                out += [["e", "I", 1 if k + 1 < embedded else 0]]
                if k + 1 < embedded:
                    out += [["to", "i", k + 1], ["w", "d", 1.0]]
            out += [["m", "I", embedded]] + [["m", "d", 0.0]] * embedded
            out += [["a", "I", embedded], ["a", "I", dims]] + [["a", "d", 0.0]] * (embedded * dims)
            out += [["o", "I", dims]] + [["o", "d", 0.0]] * dims
            out += [["p", "I", 1], ["p", "i", 0]] + [["p", "d", 0.0]] * embedded
            while i + 1 < len(items) and items[i + 1][0].startswith("projection."):
                i += 1
        elif n == "neighbors_used":
            out.append([n, fmt, 1])
        elif n == "reference":
            out.append([n, fmt, 0])
        elif n == "samples":
            out.append([n, fmt, 1 + recipes])
        elif n in ("residual_variance.size", "clip_residual_variance.size"):
            out.append([n, fmt, 0])
            while i + 1 < len(items) and items[i + 1][0].startswith(n.split(".")[0] + "["):
                i += 1
        else:
            out.append([n, fmt, v])
        i += 1
    return with_header(encode(out), version)


joints = next(v for n, _, v in items if n == "joints")
largest = (256 << 20) // (10000 * joints * 56)  # samples that fit the 256 MiB decode limit
for frames, recipes in [(20000, 3000), (10000, 3000), (10000, largest - 1), (10000, largest),
                        (2000, 19999), (2, 19999), (2, 20000)]:
    try_space(f"bomb {frames} frames x {1 + recipes} samples", bomb(frames, recipes))

# --- 3. Names and paths that are not UTF-8 (Latin-1, Shift-JIS, lone continuation bytes).
odd = os.path.join(wb, b"caf\xe9 \x83\x65\x83\x58")
os.makedirs(odd)
odd_clips = []
for k, g in enumerate(grabs[:5]):
    name = [b"caf\xe9_", b"\x83\x65\x83\x58\x83\x67_", b"\xff\xfe_", b"\x80_", b"ok_"][k]
    path = os.path.join(odd, name + os.path.basename(g))
    text = open(g, "rb").read()
    if k == 1:  # a joint name that is not UTF-8 either
        text = text.replace(b"ROOT ", b"ROOT h\xe9", 1)
    open(path, "wb").write(text)
    odd_clips.append(path)
odd_space = os.path.join(odd, b"\xe9t\xe9.space")
run("build (non-UTF-8 clip names, joint name and -o)", [b"build", odd] +
    [b"-o", odd_space, b"--samples", b"30", b"--frames", b"12"])
run("build (non-UTF-8 names, files listed)", [b"build"] + odd_clips[:1] + odd_clips[2:] +
    [b"-o", odd_space, b"--samples", b"30", b"--frames", b"12"])
run("info (non-UTF-8 space path)", [b"info", odd_space])
run("info (non-UTF-8 clips)", [b"info"] + odd_clips)
run("synth (non-UTF-8 -o)", [b"synth", odd_space, b"--at", b"0,0", b"-o",
                             os.path.join(odd, b"\xe9_out.bvh")])
run("project (non-UTF-8 clip path)", [b"project", odd_space] + odd_clips)
run("convert (non-UTF-8 in and out)", [b"convert", odd_clips[0], os.path.join(odd, b"\xfe.bvh")])
run("embed (non-UTF-8 --coords)", [b"embed", odd, b"--coords", os.path.join(odd, b"\xe9.csv")])
run("quantities (non-UTF-8 folder)", [b"quantities", odd])
run("strip (non-UTF-8 -o)", [b"strip", odd_space, b"--from", b"0,0", b"--to", b"1,1",
                             b"-o", os.path.join(odd, b"\xe9strip")])
run("info (missing non-UTF-8 path)", [b"info", os.path.join(odd, b"\xe9missing.bvh")])
run("build -o in a missing non-UTF-8 folder", [b"build", odd, b"-o", os.path.join(odd, b"\xe9/x.space")])

# --- 4. Absurd arguments.
out_space = os.path.join(wb, b"absurd.space")
three = grabs[:4]
absurd_build = [
    ["--frames", "2000000000"], ["--frames", "100000"], ["--frames", "10001"], ["--frames", "-1"],
    ["--frames", "0"], ["--frames", "1"], ["--frames", "99999999999999999999"],
    ["--samples", "10000"], ["--samples", "-1"], ["--samples", "2147483648"],
    ["--dims", "0"], ["--dims", "-1"], ["--dims", "17"], ["--dims", "1000000"],
    ["--neighbors", "0"], ["--neighbors", "-1"], ["--neighbors", "2147483647"],
    ["--epsilon", "-1"], ["--epsilon", "nan"], ["--epsilon", "inf"], ["--epsilon", "1e308"],
    ["--epsilon", "1e-320"], ["--lambda", "0"], ["--lambda", "nan"], ["--lambda", "1e308"],
    ["--lambda", "-1"], ["--time-limit", "inf"], ["--time-limit", "nan"], ["--time-limit", "-1"],
    ["--time-limit", "1e308"], ["--time-limit", "0"], ["--seed", "-1"],
    ["--seed", "18446744073709551616"], ["--passes", "0"], ["--passes", "1000000"],
    ["--passes", "-5"], ["--cycle", "sometimes"], ["--cycle", ""],
]
for extra in absurd_build:
    # A small build (50 samples, 20 frames) around the one absurd value: what is audited is
    # the answer to the value, not the cost of a normal build.
    small = {"--samples": "50", "--frames": "20"}
    small.pop(extra[0], None)
    args = [x for kv in small.items() for x in kv] + extra
    run("build " + " ".join(extra), [b"build"] + three + [b"-o", out_space] + [e.encode() for e in args])
run("build --samples 10000 (all 9 grabs, the audit's case)",
    [b"build"] + grabs + [b"-o", out_space, b"--samples", b"10000"])
for o in [b"", b"/", b"/dev/full", b"/proc/version", os.path.join(wb, b"missing/x.space"), wb,
          os.path.join(wb, b"small.space/x")]:
    run(f"build -o {o!r}", [b"build"] + three + [b"-o", o, b"--samples", b"50", b"--frames", b"20"])
    run(f"synth -o {o!r}", [b"synth", space, b"--at", b"0,0", b"-o", o])
for at in ["1e-320,0", "nan,0", "inf,0", "-inf,0", "1e400,0", "1e308,1e308", "", ",", ",,,",
           "0", "0,0,0", ",".join(["1"] * 30000), "0x10,0", "1,2junk", " 1, 2", "1e,2",
           "\xff,\xfe"]:
    run(f"synth --at {at[:20]!r}", [b"synth", space, b"--at", at.encode("latin-1"), b"-o",
                                    os.path.join(wb, b"s.bvh")])
for k in ["0", "-1", "2147483647", "99999999999", "nan"]:
    run(f"synth --neighbors {k}", [b"synth", space, b"--at", b"0,0", b"--neighbors", k.encode(),
                                   b"-o", os.path.join(wb, b"s.bvh")])
for args in [["--count", "0"], ["--count", "-1"], ["--count", "1000000"], ["--count", "2147483647"],
             ["--from", "nan,0"], ["--to", "1e308,-1e308"], ["--from", "1"]]:
    base_args = {"--from": "0,0", "--to": "1,1", "--count": "3"}
    base_args[args[0]] = args[1]
    flat = [x.encode() for kv in base_args.items() for x in kv]
    run("strip " + " ".join(args), [b"strip", space] + flat + [b"-o", os.path.join(wb, b"strip")])
for target in ["wrist_end=1e308,0,0", "wrist_end=nan,0,0", "wrist_peak=1,2", "nothing=1",
               "root_speed=-1e308", "cadence=inf", "=", "wrist_end=", "turn_rate=1,2,3,4"]:
    run(f"solve --target {target}", [b"solve", space, b"--target", target.encode(), b"-o",
                                     os.path.join(wb, b"solved.bvh")])
for args in [["--frames", "1000000"], ["--neighbors", "1000000"], ["--dims", "100"],
             ["--landmarks", "100000000"], ["--from-distances", "/dev/null"],
             ["--from-points", os.fsdecode(space)]]:
    run("embed " + " ".join(args), [b"embed"] + three + [a.encode() for a in args])
run("quantities --at on a BVH", [b"quantities", grabs[0], b"--at", b"0,0"])
run("unknown subcommand flag", [b"info", b"--frobnicate", grabs[0]])
run("many files", [b"info"] + [grabs[0]] * 2000)

# --- 5. Extra inputs (a fuzzer's corpus): BVH-looking files through info, space files through
# info and synth.
extra = 0
for d in extra_dirs:
    for f in sorted(os.listdir(d)):
        path = os.path.join(os.fsencode(d), os.fsencode(f))
        head = open(path, "rb").read(12)
        extra += 1
        if head.startswith(b"MANIMO-SPACE"):
            data = open(path, "rb").read()
            if len(data) >= 32:  # as the fuzzer decodes it: with a matching checksum
                data = with_header(data[32:], struct.unpack_from("<I", data, 12)[0])
            try_space(f"extra {f[:40]}", data)
        else:
            run(f"info extra {f[:40]}", [b"info", path])

# --- Summary.
worst_wall = max(runs, key=lambda r: r[1])
worst_cpu = max(runs, key=lambda r: r[2])
worst_rss = max(runs, key=lambda r: r[3])
signals = sum(1 for r in runs if r[4] < 0)
print(f"audit: {len(runs)} runs ({len(bad_bvh)} malformed BVH from the tests, {crafted} crafted "
      f"space files of which {accepted} decode, {extra} extra inputs); {signals} ended by a signal")
print(f"audit: worst CPU {worst_cpu[2]:.2f} s ({worst_cpu[0]}); worst wall {worst_wall[1]:.2f} s "
      f"({worst_wall[0]}); worst peak RSS {worst_rss[3] / 1024:.0f} MB ({worst_rss[0]})")
print("audit: load average " + " ".join(f"{x:.2f}" for x in os.getloadavg()))
for f in failures:
    print("FAIL " + f)
if failures:
    print(f"audit: {len(failures)} failures")
    sys.exit(1)
print("audit: every input answered without a signal, under 1 GB and 2 s of CPU")

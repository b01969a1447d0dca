#!/usr/bin/python3
"""Structured fuzzer for the three executables (elementtest, particles, report).

Mutates the shipped data files (data/elementtest, data/particles, data/reports), runs the
executables under a time and memory limit and classifies every outcome against the contract of
docs/interface.md ("Exit codes", "Input limits"):

  exit 0   outputs written, no NaN in the CSV outputs          (else: violation "nan_exit0")
  exit 1   stderr names a file and a JSON path or a file-level cause   (else: "exit1_unnamed")
  exit 2   elementtest/particles only, with meta.json in the output folder (else: "exit2_no_meta")
  exit 3   I/O error
  a signal                    -> "signal"
  no exit within --timeout    -> "hang" (or "slow" when the run had started and was writing
                                 progress: a legitimately long run, not a violation)
  any other exit code         -> "bad_exit"

Standard library only; run with Debian's /usr/bin/python3. Deterministic for a fixed --seed
(except for the timing-dependent "slow"/"hang" split). See tests/fuzz/README.md.
"""
import argparse
import json
import os
import random
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))

# ---------------------------------------------------------------------------------------------
# Seeds


def strip_comments(text):
    """Removes // and /* */ comments outside strings (the executables accept them)."""
    out, i, n, in_str = [], 0, len(text), False
    while i < n:
        c = text[i]
        if in_str:
            out.append(c)
            if c == "\\" and i + 1 < n:
                out.append(text[i + 1])
                i += 1
            elif c == '"':
                in_str = False
        elif c == '"':
            in_str = True
            out.append(c)
        elif text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
            continue
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
            continue
        else:
            out.append(c)
        i += 1
    return "".join(out)


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.loads(strip_comments(f.read()))


def shrink_element(doc):
    """Few output rows per stage: every run of a seed finishes in well under a second."""
    for st in doc.get("loading", []) if isinstance(doc.get("loading"), list) else []:
        if isinstance(st, dict):
            st["outputs"] = min(int(st.get("outputs", 100)), 10)
    return doc


def shrink_particles(doc):
    """A 6 x 6 specimen sheared to |gamma| 0.05 at a fast rate: a run takes a fraction of a s."""
    sp = doc.setdefault("specimen", {})
    sp.update({"width": 1.0, "height": 1.0, "nx": 6, "ny": 6})
    lo = doc.setdefault("loading", {})
    sign = -1.0 if float(lo.get("gamma", 1.0)) < 0 else 1.0
    lo["gamma"] = 0.05 * sign
    lo["shear_rate"] = 0.05 * sign
    out = doc.setdefault("output", {})
    out["every_gamma"] = 0.01
    out["snapshots"] = [0.025 * sign]
    return doc


def seeds(source):
    """(program, name, document, folder) tuples: the shipped files made cheap to run."""
    result = []
    mats = os.path.join(source, "data", "materials")
    for prog, folder, shrink in (("elementtest", "elementtest", shrink_element),
                                 ("particles", "particles", shrink_particles)):
        d = os.path.join(source, "data", folder)
        for name in sorted(os.listdir(d)):
            if not name.endswith(".json"):
                continue
            doc = shrink(load(os.path.join(d, name)))
            result.append((prog, name, doc, folder))
            ref = doc.get("material")
            if isinstance(ref, str):  # the same case with the material inlined (fuzzes it too)
                inl = json.loads(json.dumps(doc))
                inl["material"] = load(os.path.join(mats, os.path.basename(ref)))
                result.append((prog, "inline_" + name, inl, folder))
    tiny = load(os.path.join(source, "data", "reports", "tiny.json"))
    result.append(("report", "tiny.json", tiny, "reports"))
    return result


# ---------------------------------------------------------------------------------------------
# Mutations of a parsed document (then of its text)

EXTREME = ["1e999", "-1e999", "1e300", "-1e300", "1e-320", "0", "-0.0", "-1", "2147483648",
           "9223372036854775808", "123456789012345678901234567890", "1e19", "0.5", "3.5", "1e9",
           "-1e9", "1e-9", "1e-12", "100000", "7000", "1.2e29", "1e308", "4294967297"]
RAW = "\u0001RAW:"  # a string value replaced by raw JSON text at serialisation


def walk(doc, path=()):
    """Every (container, key) slot of the document."""
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield doc, k, path + (k,)
            yield from walk(v, path + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield doc, i, path + (i,)
            yield from walk(v, path + (i,))


def misspell(rng, key):
    if not isinstance(key, str) or not key:
        return key + "x" if isinstance(key, str) else key
    i = rng.randrange(len(key))
    op = rng.randrange(3)
    if op == 0:
        return key[:i] + key[i + 1:] or key + "_"
    if op == 1:
        return key[:i] + rng.choice("abcdefghijklmnopqrstuvwxyz_") + key[i:]
    return key[:i] + key[i:i + 1].upper() + key[i + 1:] if key[i:i + 1].islower() else key + "s"


def deep(depth):
    return RAW + "[" * depth + "]" * depth


def mutate_doc(rng, doc):
    slots = list(walk(doc))
    if not slots:
        return "noop"
    cont, key, _ = rng.choice(slots)
    op = rng.randrange(13)
    if op == 0 and isinstance(cont, dict):
        del cont[key]
        return "delete"
    if op == 1 and isinstance(cont, dict):
        v = cont.pop(key)
        cont[misspell(rng, key)] = v
        return "misspell"
    if op == 2 and isinstance(cont, dict):
        cont[rng.choice(["extra", "comment_", "x" * rng.choice([10, 100000]), "nx", "gamma"])] = 1
        return "unknown_key"
    if op == 3:
        cont[key] = rng.choice([None, True, "s", [], {}, [1, 2], {"a": 1}, 1.5, -7, ""])
        return "type_swap"
    if op in (4, 5):
        cont[key] = RAW + rng.choice(EXTREME)
        return "extreme"
    if op == 6:
        cont[key] = deep(rng.choice([70, 200, 100000]))
        return "deep"
    if op == 7:
        cont[key] = rng.choice(["x", "\u00e9", "\u0000"]) * rng.choice([1000, 100000, 500000])
        return "long_string"
    if op == 8 and isinstance(cont[key], (int, float)) and not isinstance(cont[key], bool):
        cont[key] = cont[key] * rng.choice([1e6, 1e-6, -1, 1e12, 1e-12, 0, 100, 1000])
        return "scale"
    if op == 9 and isinstance(cont[key], list):
        v = cont[key]
        cont[key] = rng.choice([[], v * rng.choice([2, 1000, 100000]), v[:1]])
        return "array"
    if op == 10 and isinstance(cont[key], str):
        cont[key] = rng.choice(["", ".", "/", "/dev/zero", "/dev/urandom", "/proc/self/mem",
                                "nope.json", "a\u0000b.json", "../materials/", "x" * 5000,
                                "../materials/elastic_table1.json\u0000junk", "/etc/shadow",
                                "../elementtest/case1.json", "/dev/null"])
        return "odd_path"
    if op == 11 and isinstance(cont, list) and cont:
        cont.append(cont[key])
        return "append"
    cont[key] = RAW + rng.choice(EXTREME)
    return "extreme"


def serialise(doc):
    text = json.dumps(doc, indent=1, ensure_ascii=False)
    # RAW strings -> their raw JSON text (json.dumps escapes the marker as \u0001RAW:).
    return re.sub(r'"\\u0001RAW:((?:[^"\\]|\\.)*)"', lambda m: m.group(1), text).encode("utf-8")


def mutate_text(rng, data):
    op = rng.randrange(6)
    if op == 0 and data:
        return data[:rng.randrange(len(data))], "truncate"
    if op == 1 and data:
        i = rng.randrange(len(data))
        return data[:i] + rng.choice([b"\xff", b"\xc0\xaf", b"\xed\xa0\x80", b"\x00"]) + data[i:], \
            "bad_utf8"
    if op == 2:
        m = list(re.finditer(rb'\n(\s*)("[^"\n]+":[^\n]*?),?\n', data))
        if m:
            x = rng.choice(m)
            dup = x.group(1) + x.group(2).rstrip(b",") + b","
            return data[:x.start() + 1] + dup + b"\n" + data[x.start() + 1:], "duplicate_key"
    if op == 3 and data:
        b = bytearray(data)
        for _ in range(rng.randrange(1, 4)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b), "byte_flip"
    return data, "none"


# ---------------------------------------------------------------------------------------------
# Running and classifying


def is_sanitized(exe):
    try:
        out = subprocess.run(["ldd", exe], capture_output=True, text=True, timeout=10).stdout
    except (OSError, subprocess.SubprocessError):
        return False
    return "libasan" in out or "libubsan" in out


def limits(mem_bytes):
    def apply():
        if mem_bytes:
            resource.setrlimit(resource.RLIMIT_AS, (mem_bytes, mem_bytes))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        os.setsid()
    return apply


NAMED = re.compile(r"\.json\b|: /| input file|no input file|-o needs|unknown option")
FILE_LEVEL = re.compile(r"malformed JSON|nesting|larger than|not a regular file|cannot open|"
                        r"no such file|NUL byte|duplicate key|overflow|cannot read|not UTF-8",
                        re.IGNORECASE)


# Columns documented as NaN in a completed run (particles/README.md: cond_K_max is NaN for SPH).
DOCUMENTED_NAN = {"cond_K_max"}


def csv_has_nan(path):
    """The first NaN cell outside the documented-NaN columns, as "column" (None: none)."""
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            header = next(f, "").strip().split(",")
            for line in f:
                for name, cell in zip(header, line.strip().split(",")):
                    if cell in ("nan", "-nan", "NaN") and name not in DOCUMENTED_NAN:
                        return name
    except OSError:
        return None
    return None


def classify(prog, rc, stderr, out_dir, timed_out):
    if timed_out:
        meta = os.path.join(out_dir, "meta.json")
        return ("slow", "") if os.path.exists(meta) else ("hang", "no meta.json at the timeout")
    if rc < 0:
        return "signal", "signal %d" % -rc
    if rc == 0:
        for root, _, files in os.walk(out_dir):
            if prog == "report" and os.sep + "runs" in root:
                continue
            for f in files:
                if f.endswith(".csv") and not (prog == "report" and f == "metrics.csv"):
                    col = csv_has_nan(os.path.join(root, f))
                    if col:
                        return "nan_exit0", "%s: %s" % (f, col)
        return "ok", ""
    if rc == 1:
        first = stderr.splitlines()[0] if stderr else ""
        if not (NAMED.search(first) and (": /" in first or FILE_LEVEL.search(first)
                                          or "needs" in first or "option" in first
                                          or "input file" in first)):
            return "exit1_unnamed", first[:200]
        if len(stderr) > 20000:
            return "exit1_long_message", "%d bytes of stderr" % len(stderr)
        return "input_error", ""
    if rc == 2:
        if prog == "report":
            return "bad_exit", "report exit 2"
        if not os.path.exists(os.path.join(out_dir, "meta.json")):
            return "exit2_no_meta", (stderr.splitlines() or [""])[-1][:200]
        return "breakdown", ""
    if rc == 3:
        return "io_error", ""
    return "bad_exit", "exit %d" % rc


VIOLATIONS = {"signal", "hang", "nan_exit0", "exit1_unnamed", "exit1_long_message",
              "exit2_no_meta", "bad_exit"}


def prepare_work(work, source):
    for sub in ("materials", "elementtest", "particles", "reports"):
        shutil.copytree(os.path.join(source, "data", sub), os.path.join(work, sub))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--bin", required=True, help="folder with elementtest, particles, report")
    ap.add_argument("--count", type=int, default=200, help="number of inputs (default 200)")
    ap.add_argument("--budget", type=float, default=0.0,
                    help="stop after this many seconds of wall time (0: no limit)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=10.0,
                    help="per-run limit [s] (times --sanitizer-slowdown under ASan)")
    ap.add_argument("--sanitizer-slowdown", type=float, default=5.0,
                    help="factor on --timeout when the executables are built with ASan/UBSan")
    ap.add_argument("--memory-mb", type=int, default=2048,
                    help="RLIMIT_AS per run (skipped under ASan)")
    ap.add_argument("--programs", default="elementtest,particles,report")
    ap.add_argument("--keep", default="", help="folder to copy the violating inputs into")
    ap.add_argument("--log", default="", help="JSON-lines log of every input's outcome")
    ap.add_argument("--fail-on-violation", action="store_true")
    args = ap.parse_args()

    progs = args.programs.split(",")
    args.bin = os.path.abspath(args.bin)
    exes = {p: os.path.join(args.bin, p) for p in progs}
    for p, e in exes.items():
        if not os.access(e, os.X_OK):
            sys.exit("fuzz: %s not found in %s" % (p, args.bin))
    asan = any(is_sanitized(e) for e in exes.values())
    mem = 0 if asan else args.memory_mb * 1024 * 1024
    timeout = args.timeout * (args.sanitizer_slowdown if asan else 1.0)
    rng = random.Random(args.seed)
    pool = [s for s in seeds(SOURCE) if s[0] in progs]
    work = tempfile.mkdtemp(prefix="geo_fuzz_")
    prepare_work(work, SOURCE)
    env = dict(os.environ, GEO_PYTHON="/bin/false", GEO_BIN_DIR=args.bin, OMP_NUM_THREADS="1")
    counts, start, log = {}, time.monotonic(), open(args.log, "w") if args.log else None
    done = 0
    try:
        for n in range(args.count):
            if args.budget and time.monotonic() - start > args.budget:
                break
            prog, name, doc, folder = rng.choice(pool)
            doc = json.loads(json.dumps(doc))
            ops = [mutate_doc(rng, doc) for _ in range(rng.choice([1, 1, 2, 3]))]
            data = serialise(doc)
            if rng.random() < 0.25:
                data, op = mutate_text(rng, data)
                ops.append(op)
            inp = os.path.join(work, folder, "fuzz_%06d.json" % n)
            with open(inp, "wb") as f:
                f.write(data)
            out_dir = os.path.join(work, "out_%06d" % n)
            argv = [exes[prog], inp, "-o", out_dir, "-q"]
            if rng.random() < 0.03:  # odd command lines
                argv = rng.choice([[exes[prog], inp, "-o", "", "-q"],
                                   [exes[prog], "/dev/zero", "-o", out_dir, "-q"],
                                   [exes[prog], work, "-o", out_dir, "-q"],
                                   [exes[prog], inp + ".missing", "-o", out_dir, "-q"]])
                ops.append("command_line")
            t0 = time.monotonic()
            timed_out, rc, err = False, 0, ""
            proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                    env=env, cwd=work, preexec_fn=limits(mem))
            try:
                _, e = proc.communicate(timeout=timeout)
                rc, err = proc.returncode, e.decode("utf-8", "replace")
            except subprocess.TimeoutExpired:
                timed_out = True
                os.killpg(proc.pid, 9)
                proc.communicate()
            verdict, detail = classify(prog, rc, err, out_dir, timed_out)
            counts[verdict] = counts.get(verdict, 0) + 1
            done += 1
            rec = {"n": n, "program": prog, "seed_file": name, "ops": ops, "exit": rc,
                   "verdict": verdict, "detail": detail, "s": round(time.monotonic() - t0, 3)}
            if log:
                log.write(json.dumps(rec) + "\n")
            if verdict in VIOLATIONS:
                print("fuzz: VIOLATION %s" % json.dumps(rec), flush=True)
                if args.keep:
                    os.makedirs(args.keep, exist_ok=True)
                    shutil.copy(inp, os.path.join(args.keep, "%s_%06d_%s.json" % (prog, n, verdict)))
            os.remove(inp)
            shutil.rmtree(out_dir, ignore_errors=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
        if log:
            log.close()
    wall = time.monotonic() - start
    viol = sum(v for k, v in counts.items() if k in VIOLATIONS)
    summary = {"inputs": done, "wall_s": round(wall, 1),
               "inputs_per_minute": round(60 * done / wall, 1) if wall > 0 else 0,
               "sanitized": asan, "timeout_s": timeout, "violations": viol,
               "signals": counts.get("signal", 0), "hangs": counts.get("hang", 0),
               "outcomes": dict(sorted(counts.items()))}
    print("fuzz: " + json.dumps(summary), flush=True)
    if args.fail_on_violation and viol:
        sys.exit(1)


if __name__ == "__main__":
    main()

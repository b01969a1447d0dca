#!/usr/bin/env python3
"""Checkpoints and --resume of the particles executable (docs/interface.md, "Checkpoints").

For short boundary-value runs (SPH and SSPH column collapses, one with a prescribed footing
released half-way, one with a load-driven rigid contact footing, a damped gravity column ending at rest, tlsph and SSPH reference-configuration collapses with
reference resets) and simple shears (SPH, SSPH, the reference configuration), a run is killed (SIGKILL) at
several steps, resumed each time, and its outputs are compared byte for byte with an
uninterrupted run's (meta.json without its wall-time keys). Also: SIGTERM -> exit 4, meta.json
status "interrupted" -> resume -> identical; real SIGKILLs at random moments with timed
checkpoints; a checkpoint of a changed input, a corrupt one and one of another build refused
(exit 1, saying why); a full disk (RLIMIT_FSIZE: writes fail with EFBIG) -> exit 3 with the
last good checkpoint kept and nothing reported as completed.

The kills at chosen steps use the executable's test hook GEO_PARTICLES_TEST_HOOK
("checkpoint_every_steps=K,raise_at_step=N,signal=KILL|TERM"), so nothing depends on timing.
"""
import argparse
import json
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

WALL_KEYS = ("wall_time_s", "particle_steps_per_s", "threads_auto")
FAILURES = []


def fail(msg):
    FAILURES.append(msg)
    print("FAIL: " + msg, flush=True)


def load_json_with_comments(path):
    text = open(path).read()
    text = re.sub(r"^\s*//.*$", "", text, flags=re.M)
    return json.loads(text)


def run(exe, args, hook=None, limit_fsize=None, check=None):
    env = dict(os.environ)
    env.pop("GEO_PARTICLES_TEST_HOOK", None)
    if hook:
        env["GEO_PARTICLES_TEST_HOOK"] = hook

    def pre():
        if limit_fsize is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_fsize, limit_fsize))

    p = subprocess.run([exe] + args + ["-q"], env=env, capture_output=True, text=True,
                       preexec_fn=pre, timeout=600)
    if check is not None and p.returncode != check:
        fail("%s %s: exit %d, expected %d: %s" % (exe, " ".join(args), p.returncode, check,
                                                   p.stderr.strip()[-500:]))
    return p


def meta_results(path):
    m = json.load(open(path))
    for k in WALL_KEYS:
        m.pop(k, None)
    return m


def compare_dirs(name, ref, out):
    """Every file of ref byte-identical in out (meta.json without wall-time keys); no extra."""
    a, b = sorted(os.listdir(ref)), sorted(os.listdir(out))
    if a != b:
        fail("%s: files differ: %s vs %s" % (name, a, b))
        return False
    ok = True
    for f in a:
        pa, pb = os.path.join(ref, f), os.path.join(out, f)
        if f == "meta.json":
            same = meta_results(pa) == meta_results(pb)
        else:
            same = open(pa, "rb").read() == open(pb, "rb").read()
        if not same:
            fail("%s: %s differs from the uninterrupted run's" % (name, f))
            ok = False
    return ok


def case_files(src, work):
    """The short runs: name -> run file path."""
    mat = os.path.join(src, "data", "materials")
    cases = {}
    col = load_json_with_comments(os.path.join(src, "data/problems/column_collapse_4mm.json"))
    col["bodies"][0]["material"] = os.path.join(mat, "dp_bui2008.json")
    col["end"] = {"time": 0.012}
    col["output"] = {"every_time": 0.001, "snapshots": [0.003, 0.006],
                     "probes": {"middle": [0.1, 0.05]}}
    cases["collapse_sph"] = col
    ssph = json.loads(json.dumps(col))
    ssph["method"] = "ssph"
    ssph["end"] = {"time": 0.006}
    ssph["options"].update({"ill_conditioned": "sph", "fallback_cond": 20})
    cases["collapse_ssph"] = ssph
    # Particle shifting (issue 21): x, X, sigma and rho moved every 3 steps, no state of its own.
    shift = json.loads(json.dumps(col))
    shift["options"]["particle_shifting"] = {"kind": "lind", "every_steps": 3}
    cases["collapse_sph_shifting"] = shift
    # A footing pressed into the column top, released half-way (the active range shrinks).
    foot = json.loads(json.dumps(col))
    foot["prescribed"] = [{"name": "footing", "region": {"rectangle": [0.04, 0.1, 0.12, 0.116]},
                           "velocity": [0.0, -0.5], "release_time": 0.006}]
    cases["footing_release"] = foot
    # A rigid contact footing (issue 21) on the column top, load-driven and free to slide
    # (its position, velocity and tangential springs are in the checkpoint).
    rig = json.loads(json.dumps(col))
    rig["rigid"] = [{"name": "footing", "region": {"rectangle": [0.04, 0.1, 0.12, 0.116]},
                     "load": {"mass": 0.5, "force": 20.0, "rate": 2000.0, "horizontal": "free"},
                     "contact": {"friction": 0.4}}]
    cases["footing_contact"] = rig
    grav = load_json_with_comments(os.path.join(src, "data/problems/gravity_column.json"))
    grav["dx"] = 0.04
    grav["walls"] = [
        {"name": "base", "region": {"rectangle": [-0.12, -0.12, 0.32, 0.0]},
         "contact": "free_slip"},
        {"name": "left", "region": {"rectangle": [-0.12, 0.0, 0.0, 1.12]},
         "contact": "free_slip"},
        {"name": "right", "region": {"rectangle": [0.2, 0.0, 0.32, 1.12]},
         "contact": "free_slip"}]
    grav["bodies"][0]["region"] = {"rectangle": [0.0, 0.0, 0.2, 1.0]}
    grav["damping"] = {"type": "local", "coefficient": 0.7}
    grav["end"] = {"time": 0.5, "rest": {"max_speed": 2e-3, "after": 0.05}}
    grav["output"] = {"every_time": 0.005, "snapshots": [0.02],
                      "probes": {"top": [0.1, 0.98]}}
    cases["gravity_rest"] = grav
    # The formulations of issue 20: the adjoint divergence (reverse index) with the graded
    # operator, and tlsph (reference configuration, the sticks flag, hourglass control).
    adj = json.loads(json.dumps(grav))
    adj["method"] = "ssph"
    adj["options"] = {"divergence": "adjoint", "ill_conditioned": "graded", "fallback_cond": 25}
    adj["end"] = {"time": 0.04}
    cases["gravity_ssph_adjoint"] = adj
    tl = json.loads(json.dumps(grav))
    tl["method"] = "tlsph"
    tl["options"] = {}
    tl["end"] = {"time": 0.04}
    cases["gravity_tlsph"] = tl
    # The updated total-Lagrangian scheme (options.reference_update): resets of the reference
    # configuration (reference positions, densities, F_ref, F_rel and the rebuilt table) in
    # the checkpoint, for tlsph and SSPH's reference configuration.
    tlc = json.loads(json.dumps(col))
    tlc["method"] = "tlsph"
    tlc["options"] = {"artificial_viscosity": {"alpha": 0.1, "beta": 0.0}, "hourglass": 0,
                      "reference_update": {"threshold": 0.002, "every": 9}}
    cases["collapse_tlsph_reset"] = tlc
    ssr = json.loads(json.dumps(tlc))
    ssr["method"] = "ssph"
    ssr["end"] = {"time": 0.006}
    ssr["options"] = {"configuration": "reference", "divergence": "adjoint",
                      "deformation_gradient": "gradient", "reference_update": {"every": 5}}
    cases["collapse_ssph_reference_reset"] = ssr
    for name, base, extra in (("shear_sph", "case1_sph.json", {}),
                              ("shear_ssph", "case1_ssph.json", {}),
                              ("shear_reference", "case1_sph.json",
                               {"configuration": "reference"})):
        sh = load_json_with_comments(os.path.join(src, "data/particles", base))
        sh["material"] = os.path.join(mat, "sand_case1.json")
        sh["loading"]["gamma"] = 0.04
        sh["output"] = {"every_gamma": 0.004, "snapshots": [0.01, 0.02]}
        sh.setdefault("options", {}).update(extra)
        cases[name] = sh
    paths = {}
    for name, j in cases.items():
        p = os.path.join(work, name + ".json")
        json.dump(j, open(p, "w"), indent=1)
        paths[name] = p
    return paths


def steps_of(meta_path):
    return json.load(open(meta_path))["steps"]


def kill_and_resume(exe, name, path, ref, work):
    """SIGKILL at three steps (checkpoints every n/7 steps), resumed each time."""
    n = steps_of(os.path.join(ref, "meta.json"))
    every = max(1, n // 7)
    kills = [n // 5, n // 2 + 1, (4 * n) // 5 + 3]
    out = os.path.join(work, name + "_killed")
    args = [path, "-o", out]
    first = True
    for k in kills:
        p = run(exe, args + (["--resume"] if not first else []),
                hook="checkpoint_every_steps=%d,raise_at_step=%d" % (every, k))
        first = False
        if p.returncode != -signal.SIGKILL:
            fail("%s: expected a SIGKILL at step %d, got exit %d: %s" % (name, k, p.returncode,
                                                                       p.stderr[-300:]))
            return
        if not os.path.exists(os.path.join(out, "checkpoint.bin")):
            fail("%s: no checkpoint after the kill at step %d" % (name, k))
        if json.load(open(os.path.join(out, "meta.json")))["status"] != "running":
            fail("%s: a killed run's meta.json must say running" % name)
    run(exe, args + ["--resume"], check=0)
    if compare_dirs(name + " (3 x SIGKILL)", ref, out):
        print("ok  %s: SIGKILL at steps %s of %d, resumed: byte-identical" % (name, kills, n))


def term_and_resume(exe, name, path, ref, work):
    n = steps_of(os.path.join(ref, "meta.json"))
    out = os.path.join(work, name + "_term")
    p = run(exe, [path, "-o", out], hook="raise_at_step=%d,signal=TERM" % (n // 3), check=4)
    meta = json.load(open(os.path.join(out, "meta.json")))
    if meta["status"] != "interrupted" or "SIGTERM" not in meta.get("reason", ""):
        fail("%s: SIGTERM: meta.json status %r reason %r" % (name, meta["status"],
                                                             meta.get("reason")))
    if meta["steps"] != n // 3:
        fail("%s: SIGTERM at step %d: meta.json steps %d" % (name, n // 3, meta["steps"]))
    if os.path.exists(os.path.join(out, "final_particles.csv")):
        fail("%s: an interrupted run must not write final_particles.csv" % name)
    run(exe, [path, "-o", out, "--resume"], check=0)
    if compare_dirs(name + " (SIGTERM)", ref, out):
        print("ok  %s: SIGTERM at step %d -> exit 4, interrupted -> resumed: byte-identical"
              % (name, n // 3))
    # Resuming a run that has ended changes nothing.
    before = {f: open(os.path.join(out, f), "rb").read() for f in os.listdir(out)}
    p = run(exe, [path, "-o", out, "--resume"], check=0)
    after = {f: open(os.path.join(out, f), "rb").read() for f in os.listdir(out)}
    if before != after:
        fail("%s: --resume of a completed run changed its folder" % name)


def random_kills(exe, name, path, ref, work, seed):
    """Real SIGKILLs at random moments, checkpoints every 20 ms of wall time."""
    rng = random.Random(seed)
    j = json.load(open(path))
    j["output"]["checkpoint_every_s"] = 0.02
    p2 = os.path.join(work, name + "_timed.json")
    json.dump(j, open(p2, "w"), indent=1)
    ref2 = os.path.join(work, name + "_timed_ref")
    run(exe, [p2, "-o", ref2], check=0)
    out = os.path.join(work, name + "_random")
    kills = 0
    for attempt in range(12):
        args = [exe, p2, "-o", out, "-q"] + (["--resume"] if attempt else [])
        proc = subprocess.Popen(args, stderr=subprocess.PIPE)
        time.sleep(rng.uniform(0.02, 0.4))
        if proc.poll() is None:
            proc.kill()
            kills += 1
        proc.wait()
        if proc.returncode == 0:
            break
        if proc.returncode != -signal.SIGKILL:
            fail("%s: random kill: exit %d: %s" % (name, proc.returncode,
                                                   proc.stderr.read()[-300:]))
            return
    run(exe, [p2, "-o", out, "--resume"], check=0)
    if compare_dirs(name + " (random SIGKILLs)", ref2, out):
        print("ok  %s: %d SIGKILLs at random moments, resumed: byte-identical" % (name, kills))


def refusals(exe, path, work):
    j = json.load(open(path))
    out = os.path.join(work, "refused")
    n = 40
    run(exe, [path, "-o", out], hook="raise_at_step=%d,signal=TERM" % n, check=4)
    saved = os.path.join(work, "refused_saved")
    shutil.copytree(out, saved)
    # A changed input: the folder's meta.json and its checkpoint are another input's.
    j2 = json.loads(json.dumps(j))
    j2["bodies"][0]["density"] = j["bodies"][0]["density"] * 1.01
    p2 = os.path.join(work, "changed.json")
    json.dump(j2, open(p2, "w"), indent=1)
    p = run(exe, [p2, "-o", out, "--resume"], check=1)
    if "another input" not in p.stderr:
        fail("changed input: the message must say why: %r" % p.stderr)
    else:
        print("ok  changed input refused: %s" % p.stderr.strip())
    # The checkpoint's own check (meta.json removed, so only the checkpoint speaks).
    os.remove(os.path.join(out, "meta.json"))
    p = run(exe, [p2, "-o", out, "--resume"], check=1)
    if "checkpoint of another input" not in p.stderr or "checkpoint.bin" not in p.stderr:
        fail("changed input (checkpoint only): %r" % p.stderr)
    else:
        print("ok  changed input refused by the checkpoint: %s" % p.stderr.strip())
    # A corrupt checkpoint (one payload byte flipped), one of another build and one of another
    # format version. Header: magic 8, version 4, byte order 4, input hash 8, build-id length
    # 8, build id.
    ck = os.path.join(out, "checkpoint.bin")
    good = open(os.path.join(saved, "checkpoint.bin"), "rb").read()

    def flipped(offset, xor):
        data = bytearray(good)
        data[offset] ^= xor
        return data

    for label, data, phrase in (("corrupt", flipped(len(good) - 100, 0xFF), "checksum"),
                                ("another build's", flipped(32, 0x01), "another build"),
                                ("another format version's", flipped(8, 0x02), "format version")):
        open(ck, "wb").write(data)
        p = run(exe, [path, "-o", out, "--resume"], check=1)
        if phrase not in p.stderr:
            fail("%s checkpoint: %r" % (label, p.stderr))
        else:
            print("ok  %s checkpoint refused: %s" % (label, p.stderr.strip()))


def disk_full(exe, name, path, ref, work):
    """Writes beyond a file-size limit fail (EFBIG, as on a full disk): exit 3, the last good
    checkpoint kept, meta.json not completed; --resume without the limit completes."""
    n = steps_of(os.path.join(ref, "meta.json"))
    out = os.path.join(work, name + "_full")
    run(exe, [path, "-o", out], hook="raise_at_step=%d,signal=TERM" % (n // 4), check=4)
    size = os.path.getsize(os.path.join(out, "checkpoint.bin"))
    good = open(os.path.join(out, "checkpoint.bin"), "rb").read()
    # The next checkpoint (a few history rows longer) no longer fits; the other files do.
    biggest_other = max(os.path.getsize(os.path.join(ref, f)) for f in os.listdir(ref))
    limit = size + 16
    if biggest_other >= limit:
        print("skip disk full: outputs larger than the checkpoint")
        return
    p = run(exe, [path, "-o", out, "--resume"], hook="checkpoint_every_steps=%d" % max(1, n // 6),
            limit_fsize=limit, check=3)
    meta = json.load(open(os.path.join(out, "meta.json")))
    if meta["status"] == "completed":
        fail("disk full: meta.json must not say completed")
    if open(os.path.join(out, "checkpoint.bin"), "rb").read() != good:
        fail("disk full: the last good checkpoint was not kept")
    if any(".tmp." in f for f in os.listdir(out)):
        fail("disk full: a temporary file was left: %s" % os.listdir(out))
    run(exe, [path, "-o", out, "--resume"], check=0)
    if compare_dirs(name + " (disk full, then resumed)", ref, out):
        print("ok  %s: disk full -> exit 3 (%s), checkpoint kept, resumed: byte-identical"
              % (name, p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--particles", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--only", default="")
    ap.add_argument("--keep", action="store_true")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="geo_checkpoint_")
    exe = os.path.abspath(a.particles)
    a.source = os.path.abspath(a.source)
    try:
        paths = case_files(a.source, work)
        refs = {}
        for name, path in paths.items():
            if a.only and not re.search(a.only, name):
                continue
            ref = os.path.join(work, name + "_ref")
            if run(exe, [path, "-o", ref], check=0).returncode != 0:
                continue
            refs[name] = ref
            if os.path.exists(os.path.join(ref, "checkpoint.bin")):
                fail("%s: a completed run must not leave its checkpoint" % name)
            kill_and_resume(exe, name, path, ref, work)
        if "collapse_sph" in refs:
            term_and_resume(exe, "collapse_sph", paths["collapse_sph"], refs["collapse_sph"], work)
            random_kills(exe, "collapse_sph", paths["collapse_sph"], refs["collapse_sph"], work, 7)
            refusals(exe, paths["collapse_sph"], work)
            disk_full(exe, "collapse_sph", paths["collapse_sph"], refs["collapse_sph"], work)
        if "collapse_tlsph_reset" in refs:
            random_kills(exe, "collapse_tlsph_reset", paths["collapse_tlsph_reset"],
                         refs["collapse_tlsph_reset"], work, 11)
        if "shear_ssph" in refs:
            term_and_resume(exe, "shear_ssph", paths["shear_ssph"], refs["shear_ssph"], work)
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)
        else:
            print("kept " + work)
    if FAILURES:
        print("%d failure(s)" % len(FAILURES))
        return 1
    print("all checkpoint tests passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Runs a generated hostile corpus through every `seedwood` command and counts crashes, hangs and
wrong accepts (the table of docs/reliability.md).

  tests/fuzz/hostile_corpus.py build/release/editor/seedwood [--mutations N] [--packs P] [--seed S]

Inputs: the structural attacks of issue #11 (each must be refused: a command exiting 0 on one is a
wrong accept), N random byte/token mutations of the presets (either answer is fine; only a crash
or a hang counts) and P damaged seed packs of the preset forests, packed by `seedwood pack` (a bit flip
or a truncation: each must be refused, the pack's CRC-32 and sizes cover every byte). A crash is a signal or an exit code other than 0, 1, 2 (3: simulate's NaN); a hang
is a run over the timeout.
"""
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PRESETS = os.path.join(ROOT, "presets")
TIMEOUT = 60


def preset(rel):
    with open(os.path.join(PRESETS, rel), "rb") as f:
        return f.read()


def attacks(tmp):
    """(name, path) of inputs every command must refuse."""
    out = []

    def put(name, data, sub=""):
        d = os.path.join(tmp, "attacks", sub)
        os.makedirs(d, exist_ok=True)
        p = os.path.join(d, name)
        with open(p, "wb") as f:
            f.write(data)
        out.append((name, p))
        return p

    sp = b'{"format": "seedwood.species", "version": 1'
    put("deep.json", sp + b', "x": ' + b"[" * 110000 + b"]" * 110000 + b"}")
    put("keys.json", sp + b", " + b",".join(b'"k%d": 0' % i for i in range(200000)) + b"}")
    put("empty-objects.json", b"[" + b",".join([b"{}"] * 2000000) + b"]")
    put("nested-arrays-forest.json", b'{"format": "seedwood.forest", "version": 1, "x": ' + b"[" * 5000 + b"]" * 5000 + b"}")
    put("duplicate-keys.json", sp + b', "trunk": {"length": 3}, "trunk": {"length": 30}}')
    put("forest-as-species.json", preset("forests/grove.json").replace(b"seedwood.forest", b"seedwood.species"))
    put("species-as-forest.json", preset("species/oak.json").replace(b"seedwood.species", b"seedwood.forest"))
    put("not-json.txt", b"root:x:0:0:root:/root:/bin/bash\n")
    put("other-format.json", b'{"format": "secret", "version": 1}')
    put("scale-1e-15.json", json.dumps({"format": "seedwood.forest", "version": 1, "species": [{"id": "a", "params": {}}],
                                         "trees": [{"species": "a", "scale": 1e-15}]}).encode())
    put("huge-force.json", json.dumps({"format": "seedwood.forest", "version": 1, "winds": [{"force": [1e30, 0, 0]}]}).encode())
    heavy = {"id": "h", "params": {"levels": [{"children": 12}, {"children": 12}, {"children": 12}], "leaves": {"perBranch": 40}}}
    put("too-heavy.json", json.dumps({"format": "seedwood.forest", "version": 1, "species": [heavy],
                                       "trees": [{"species": "h", "seed": i} for i in range(300)]}).encode())
    put("too-many-trees.json", json.dumps({"format": "seedwood.forest", "version": 1, "species": [{"id": "a", "params": {}}],
                                            "trees": [{"species": "a", "seed": i} for i in range(100000)]}).encode())
    for name, path in [("dotdot.json", "../../../../../../etc/passwd"), ("absolute.json", "/etc/passwd"),
                       ("nul.json", "oak.json\u0000junk"), ("fifo-species.json", "pipe.json")]:
        put(name, json.dumps({"format": "seedwood.forest", "version": 1, "species": [{"id": "a", "path": path}],
                              "trees": [{"species": "a"}]}).encode(), "forests")
    shutil.copy(os.path.join(PRESETS, "species/oak.json"), os.path.join(tmp, "attacks/forests/oak.json"))
    os.mkfifo(os.path.join(tmp, "attacks/forests/pipe.json"))
    os.symlink("/etc/passwd", os.path.join(tmp, "attacks/forests/link.json"))
    put("symlink.json", json.dumps({"format": "seedwood.forest", "version": 1, "species": [{"id": "a", "path": "link.json"}],
                                     "trees": [{"species": "a"}]}).encode(), "forests")
    fifo = os.path.join(tmp, "attacks/fifo.json")
    os.mkfifo(fifo)
    out.append(("fifo.json", fifo))
    out.append(("dev-zero", "/dev/zero"))
    out.append(("directory", os.path.join(tmp, "attacks")))
    return out


TOKENS = [b"1e39", b"-1e39", b"NaN", b"null", b"[]", b"{}", b'"\\u0000"', b"1e-15", b"0", b"-1", b"4294967296",
          b'"../../etc/passwd"', b"[[[[[[[[[[[[[[[[[[[[[[[[", b'"' + b"x" * 300 + b'"', b"true", b"0.005", b"1e308"]


def mutate(rng, data):
    data = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        op = rng.randrange(4)
        i = rng.randrange(len(data))
        if op == 0:
            data[i] = rng.randrange(256)
        elif op == 1:
            del data[i:i + rng.randint(1, 16)]
        elif op == 2:
            # Replace a number or a value by a hostile token.
            j = i
            while j < len(data) and data[j:j + 1] not in (b",", b"}", b"]", b"\n"):
                j += 1
            data[i:j] = rng.choice(TOKENS)
        else:
            k = rng.randrange(len(data))
            data[i:i] = data[k:k + rng.randint(1, 64)]
    return bytes(data)


def commands(exe, path, tmp):
    out_png = os.path.join(tmp, "out.png")
    return [
        ("validate", [exe, "validate", path]),
        ("info", [exe, "info", path, "--json"]),
        ("fmt --check", [exe, "fmt", "--check", path]),
        ("render", [exe, "render", path, "-o", out_png, "--width", "64", "--height", "48", "--budget", "20000"]),
        ("simulate", [exe, "simulate", path, "--duration", "0.5", "--json"]),
    ]


def damaged_packs(exe, tmp, rng, count):
    """(name, path) of `count` seed packs of the preset forests, each with one bit flipped or cut short."""
    d = os.path.join(tmp, "packs")
    os.makedirs(d)
    packs = []
    for forest in sorted(os.listdir(os.path.join(PRESETS, "forests"))):
        out = os.path.join(d, forest.replace(".json", ".swpack"))
        subprocess.run([exe, "pack", os.path.join(PRESETS, "forests", forest), "-o", out], check=True,
                       stdout=subprocess.DEVNULL)
        with open(out, "rb") as f:
            packs.append(f.read())
    out = []
    for i in range(count):
        data = bytearray(rng.choice(packs))
        if i % 2 == 0:
            bit = rng.randrange(8 * len(data))
            data[bit // 8] ^= 1 << (bit % 8)
        else:
            del data[rng.randrange(len(data)):]
        p = os.path.join(d, "p%04d.swpack" % i)
        with open(p, "wb") as f:
            f.write(bytes(data))
        out.append(("p%04d" % i, p))
    return out


def main():
    exe = os.path.abspath(sys.argv[1])
    n = int(sys.argv[sys.argv.index("--mutations") + 1]) if "--mutations" in sys.argv else 200
    n_packs = int(sys.argv[sys.argv.index("--packs") + 1]) if "--packs" in sys.argv else 40
    seed = int(sys.argv[sys.argv.index("--seed") + 1]) if "--seed" in sys.argv else 1
    rng = random.Random(seed)
    tmp = tempfile.mkdtemp(prefix="seedwood-hostile-")
    try:
        inputs = [(name, path, True) for name, path in attacks(tmp)]
        mdir = os.path.join(tmp, "mutations", "forests")
        os.makedirs(mdir)
        os.makedirs(os.path.join(tmp, "mutations", "species"))
        for s in os.listdir(os.path.join(PRESETS, "species")):
            shutil.copy(os.path.join(PRESETS, "species", s), os.path.join(tmp, "mutations", "species", s))
        sources = [preset("species/" + s) for s in sorted(os.listdir(os.path.join(PRESETS, "species")))]
        sources.append(preset("forests/grove.json"))
        for i in range(n):
            p = os.path.join(mdir, "m%04d.json" % i)
            with open(p, "wb") as f:
                f.write(mutate(rng, rng.choice(sources)))
            inputs.append(("m%04d" % i, p, False))
        inputs += [(name, path, True) for name, path in damaged_packs(exe, tmp, rng, n_packs)]
        runs = crashes = hangs = wrong = 0
        findings = []
        for name, path, must_refuse in inputs:
            for cmd_name, cmd in commands(exe, path, tmp):
                runs += 1
                try:
                    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=TIMEOUT)
                except subprocess.TimeoutExpired:
                    hangs += 1
                    findings.append("hang: %s %s" % (cmd_name, name))
                    continue
                if r.returncode < 0 or r.returncode not in (0, 1, 2, 3):
                    crashes += 1
                    findings.append("crash (%d): %s %s: %s" % (r.returncode, cmd_name, name, r.stderr[-300:]))
                elif must_refuse and r.returncode == 0:
                    wrong += 1
                    findings.append("wrong accept: %s %s" % (cmd_name, name))
        for f in findings:
            print(f)
        print("inputs %d (attacks %d, mutations %d, damaged packs %d), command runs %d, crashes %d, hangs %d, "
              "wrong accepts %d" % (len(inputs), len(inputs) - n - n_packs, n, n_packs, runs, crashes, hangs, wrong))
        return 1 if crashes or hangs or wrong else 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Writes the shipped forest presets (presets/forests/*.json): a small grove for the editor and
the 256-tree forest of the paper's full-forest experiment. Deterministic (fixed seed).
Run `seedwood fmt` on the output to put it in canonical form."""
import json, math, os, random, sys

SPECIES = ["oak", "pine", "birch", "willow", "bush", "winter"]

def entry(sid):
    return {"id": sid, "path": "../species/%s.json" % sid}

def tree(sid, seed, x, y, yaw, scale):
    return {"species": sid, "seed": seed, "position": [round(x, 2), round(y, 2), 0.0], "yaw": round(yaw, 1),
            "scale": round(scale, 2)}

def wind(name, kind, radius, force, pulsation, keys, interp="catmull-rom", wrap="loop", speed=1.0, mean=0.0,
         turbulence=0.0):
    return {"name": name, "kind": kind, "radius": radius, "force": force, "pulsation": pulsation, "phase": 0.0,
            "edgeSoftness": 0.25, "mean": mean, "turbulence": turbulence,
            "trajectory": {"interpolation": interp, "wrap": wrap, "speed": speed,
                           "keys": [{"t": t, "center": c} for t, c in keys]}}

def forest(name, trees, winds, camera):
    return {"format": "seedwood.forest", "version": 1, "name": name, "animation": "default", "camera": camera,
            "species": [entry(s) for s in SPECIES], "trees": trees, "winds": winds,
            "globalWind": {"enabled": False, "force": [0.4, 0.1, 0.0], "gustAmplitude": 0.5, "gustPulsation": 1.2,
                           "turbulence": 0.2}}

def grove():
    layout = [("oak", -9, 4), ("pine", 8, 10), ("birch", 3, -3), ("willow", -3, -12), ("bush", -1, 2),
              ("winter", 14, -6), ("pine", 16, 12), ("birch", 6, -6), ("bush", 9, 0), ("oak", -20, 14),
              ("bush", -10, -4), ("birch", -14, -8)]
    rng = random.Random(7)
    trees = [tree(s, 100 + i, x, y, rng.uniform(0, 360), rng.uniform(0.85, 1.15)) for i, (s, x, y) in enumerate(layout)]
    winds = [wind("breeze", "disk", 14, [1.5, 0.4, 0.0], 3.1416, [(0, [-25, 0]), (10, [25, 5]), (20, [-25, 0])],
                  mean=0.3)]
    cam = {"target": [0.0, 0.0, 4.5], "yaw": 20.0, "pitch": 10.0, "distance": 42.0, "fovY": 45.0}
    return forest("Grove", trees, winds, cam)

def forest256():
    rng = random.Random(2001)
    trees = []
    spacing = 9.0
    weights = [("oak", 5), ("pine", 5), ("birch", 4), ("willow", 2), ("bush", 3), ("winter", 1)]
    bag = [s for s, w in weights for _ in range(w)]
    for j in range(16):
        for i in range(16):
            x = (i - 7.5) * spacing + rng.uniform(-3, 3)
            y = (j - 7.5) * spacing + rng.uniform(-3, 3)
            # Pines gather on one side, willows near the "stream" along y = -30.
            s = rng.choice(bag)
            if x > 35 and rng.random() < 0.5: s = "pine"
            if abs(y + 25) < 8 and rng.random() < 0.4: s = "willow"
            trees.append(tree(s, 1000 + j * 16 + i, x, y, rng.uniform(0, 360), rng.uniform(0.8, 1.2)))
    winds = [
        wind("gust A", "disk", 25, [1.5, 0.5, 0.0], 3.1416, [(0, [-110, -60]), (20, [110, -20]), (40, [-110, -60])], mean=0.3),
        wind("gust B", "disk", 18, [-0.8, 1.4, 0.0], 4.0, [(0, [40, -110]), (15, [20, 110]), (30, [40, -110])]),
        wind("whirlwind", "whirlwind", 15, [2.0, 0.0, 0.0], 2.5, [(0, [-40, 40]), (12, [0, 60]), (24, [-40, 40])]),
        wind("blast", "blast", 20, [2.5, 0.0, 0.0], 6.0, [(0, [60, 60])], interp="linear", wrap="clamp"),
    ]
    cam = {"target": [0.0, 0.0, 4.0], "yaw": 35.0, "pitch": 18.0, "distance": 125.0, "fovY": 45.0}
    return forest("Forest of 256 trees", trees, winds, cam)

if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "presets", "forests")
    os.makedirs(out, exist_ok=True)
    for name, f in [("grove", grove()), ("forest256", forest256())]:
        with open(os.path.join(out, name + ".json"), "w") as fh:
            json.dump(f, fh, indent=2)
            fh.write("\n")

#!/usr/bin/env python3
"""Writes the shipped species presets (presets/species/*.json) from compact tables.

The JSON is then put into canonical form by `seedwood fmt`, so the files stay byte-exact
under load -> save. Edit the tables here or the JSON directly (both are fine; this is a start).
"""
import json, os, sys

LEVEL_KEYS = ["children", "childrenVariation", "insertMin", "insertMax", "lengthRatio", "lengthFalloff",
              "radiusRatio", "angle", "angleVariation", "rollStep", "rollVariation", "curvature", "leader"]

def level(children, var, imin, imax, ratio, falloff, radius, angle, avar, roll=137.5, rvar=15, curv=0, leader=False):
    return dict(zip(LEVEL_KEYS, [children, var, imin, imax, ratio, falloff, radius, angle, avar, roll, rvar, curv, leader]))

def species(name, trunk, levels, noise, leaves, bark):
    return {"format": "seedwood.species", "version": 1, "name": name, "trunk": trunk, "levels": levels,
            "noise": noise, "leaves": leaves, "bark": {"color": bark}}

PRESETS = {
  "oak": species("Broad oak",
    {"length": 3.6, "diameter": 0.75, "taper": 0.5, "curvature": 3},
    [level(6, 1, 0.55, 1.0, 1.7, 0.3, 0.6, 55, 12, curv=-3),
     level(8, 2, 0.15, 0.95, 0.6, 0.3, 0.45, 50, 15, curv=-4),
     level(8, 2, 0.2, 1.0, 0.45, 0.2, 0.5, 50, 15)],
    {"amplitude": 0.3, "frequency": 1.3, "wobble": 0.08},
    {"perBranch": 24, "size": 0.3, "aspect": 0.6, "shape": 0.75, "droop": 10,
     "color": [0.13, 0.27, 0.05], "colorVariation": 0.2},
    [0.30, 0.24, 0.18]),
  "pine": species("Conical fir",
    {"length": 14, "diameter": 0.45, "taper": 0.08, "curvature": 0.5},
    [level(52, 4, 0.1, 1.0, 0.33, 0.95, 0.18, 82, 6, curv=-5),
     level(12, 2, 0.1, 1.0, 0.4, 0.3, 0.5, 60, 10, curv=-10)],
    {"amplitude": 0.12, "frequency": 1.0, "wobble": 0.01},
    {"perBranch": 40, "size": 0.3, "aspect": 0.16, "shape": 0.0, "droop": 5,
     "color": [0.06, 0.17, 0.07], "colorVariation": 0.1},
    [0.26, 0.19, 0.15]),
  "birch": species("Slender birch",
    {"length": 10, "diameter": 0.24, "taper": 0.22, "curvature": 2},
    [level(18, 3, 0.3, 1.0, 0.45, 0.55, 0.3, 42, 10, curv=-8),
     level(6, 2, 0.2, 1.0, 0.55, 0.2, 0.4, 40, 10, curv=-25),
     level(4, 1, 0.2, 1.0, 0.5, 0.2, 0.5, 35, 10, curv=-20)],
    {"amplitude": 0.15, "frequency": 1.0, "wobble": 0.03},
    {"perBranch": 18, "size": 0.16, "aspect": 0.75, "shape": 0.6, "droop": 25,
     "color": [0.30, 0.48, 0.10], "colorVariation": 0.15},
    [0.86, 0.84, 0.79]),
  "willow": species("Weeping willow",
    {"length": 3.5, "diameter": 0.6, "taper": 0.6, "curvature": 3},
    [level(7, 1, 0.7, 1.0, 1.4, 0.1, 0.55, 45, 10, curv=-8),
     level(12, 2, 0.15, 1.0, 0.85, 0.2, 0.35, 40, 10, curv=-45),
     level(12, 2, 0.1, 1.0, 0.5, 0.2, 0.5, 25, 10, curv=-60)],
    {"amplitude": 0.15, "frequency": 1.0, "wobble": 0.04},
    {"perBranch": 36, "size": 0.26, "aspect": 0.2, "shape": 0.2, "droop": 50,
     "color": [0.27, 0.42, 0.10], "colorVariation": 0.12},
    [0.33, 0.27, 0.20]),
  "bush": species("Round bush",
    {"length": 0.6, "diameter": 0.08, "taper": 0.6, "curvature": 0},
    [level(8, 2, 0.0, 0.3, 2.0, 0.0, 0.7, 35, 20, curv=8),
     level(6, 1, 0.2, 1.0, 0.5, 0.2, 0.5, 45, 10),
     level(4, 1, 0.2, 1.0, 0.5, 0.2, 0.5, 45, 10)],
    {"amplitude": 0.2, "frequency": 1.0, "wobble": 0.05},
    {"perBranch": 14, "size": 0.09, "aspect": 0.7, "shape": 0.8, "droop": 0,
     "color": [0.15, 0.32, 0.10], "colorVariation": 0.15},
    [0.30, 0.25, 0.20]),
  "winter": species("Dead winter tree",
    {"length": 5, "diameter": 0.6, "taper": 0.5, "curvature": 4},
    [level(5, 1, 0.5, 0.98, 0.9, 0.3, 0.55, 50, 15, curv=2),
     level(5, 2, 0.2, 0.95, 0.55, 0.3, 0.45, 45, 20, curv=-3),
     level(4, 1, 0.3, 1.0, 0.5, 0.2, 0.5, 45, 20),
     level(3, 1, 0.3, 1.0, 0.5, 0.2, 0.5, 40, 20)],
    {"amplitude": 0.35, "frequency": 1.6, "wobble": 0.1},
    {"perBranch": 0, "size": 0.1, "aspect": 0.6, "shape": 0.7, "droop": 0,
     "color": [0.3, 0.3, 0.2], "colorVariation": 0.1},
    [0.30, 0.29, 0.28]),
}

if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "presets", "species")
    os.makedirs(out, exist_ok=True)
    for key, sp in PRESETS.items():
        with open(os.path.join(out, key + ".json"), "w") as f:
            json.dump(sp, f, indent=2)
            f.write("\n")

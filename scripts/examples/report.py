"""What the examples do, read from squashpose itself: `squashpose inspect`
(σ, its suggestion, warnings) and the per-frame weights a bake writes as CSV.
The rig is never computed here, so the examples are checked by the same
code that ships.

Checks: inspect accepts every scene, and in every layer that interpolates
exactly (weights "exact", λ = 0) each enabled instance has α = 1 on its own
frame and every other instance α = 0 there — what makes a sculpt come back
as it was sculpted.
"""
import csv
import json
import os
import shutil
import subprocess
import tempfile

from .settings import ROOT

EXACT_TOLERANCE = 1e-6


class CheckFailed(Exception):
    pass


def find_squashpose(given=None):
    """The squashpose command: the one given, $SQUASHPOSE_CLI, the build
    folder's, or the one on PATH; None when there is none."""
    for candidate in (given, os.environ.get("SQUASHPOSE_CLI"), os.path.join(ROOT, "build", "cli", "squashpose")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    return shutil.which("squashpose")


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise CheckFailed("%s exited %d: %s" % (" ".join(command), result.returncode, result.stderr.strip()))
    return result.stdout


def inspect_layers(squashpose, scene_path):
    """inspect's text, one block per layer, in layer order."""
    out = run([squashpose, "inspect", scene_path])
    blocks = []
    for line in out.splitlines():
        if line.startswith("layer "):
            blocks.append([])
        if blocks:
            blocks[-1].append(line)
    return blocks


def sigma_line(block):
    for line in block:
        if line.strip().startswith("sigma:"):
            return line.strip()[len("sigma:"):].strip()
    return "?"


def warnings_of(block):
    at = next((i for i, line in enumerate(block) if line.strip().startswith("warnings")), None)
    if at is None or block[at].strip() == "warnings: none":
        return []
    return [line.strip()[2:] for line in block[at + 1:] if line.strip().startswith("- ")]


def baked_weights(squashpose, scene_path, scene):
    """{layer name: (instance names, [(frame, [α...])])} from the bake's CSV."""
    folder = tempfile.mkdtemp(prefix="squashpose-examples-")
    try:
        run([squashpose, "bake", scene_path, "--formats", "csv", "-o", folder, "--quiet"])
        name = scene["output"]["name"]
        layers = {}
        for layer in scene["layers"]:
            safe = "".join(c if c.isalnum() or c in "._-" else "_" for c in layer["name"])
            path = os.path.join(folder, "%s.%s.csv" % (name, safe))
            with open(path, newline="") as f:
                rows = list(csv.reader(f))
            columns = [i for i, h in enumerate(rows[0]) if h.startswith("alpha:")]
            names = [rows[0][i][len("alpha:"):] for i in columns]
            table = [(int(r[0]), [float(r[i]) for i in columns]) for r in rows[1:]]
            layers[layer["name"]] = (names, table)
        return layers
    finally:
        shutil.rmtree(folder)


def check_exact_layer(scene_name, layer, names, table):
    if layer.get("weights", "exact") != "exact" or layer.get("lambda", 0) != 0:
        return
    alphas_at = dict(table)
    instances = [i for i in layer["instances"] if i.get("enabled", True)]
    for k, instance in enumerate(instances):
        alphas = alphas_at[instance["frame"]]
        for j, a in enumerate(alphas):
            want = 1.0 if j == k else 0.0
            if abs(a - want) > EXACT_TOLERANCE:
                raise CheckFailed("%s / %s: at frame %d (instance %s) alpha:%s is %.9g, expected %g"
                                  % (scene_name, layer["name"], instance["frame"], instance["name"], names[j], a,
                                     want))


def check_and_report(squashpose, scene_paths, print_tables):
    """Runs the checks on every scene; prints each layer's σ, warnings and
    (print_tables) α over the shot."""
    for path in scene_paths:
        with open(path) as f:
            scene = json.load(f)
        name = scene["output"]["name"]
        blocks = inspect_layers(squashpose, path)
        weights = baked_weights(squashpose, path, scene)
        for layer, block in zip(scene["layers"], blocks):
            names, table = weights[layer["name"]]
            check_exact_layer(name, layer, names, table)
            if not print_tables:
                continue
            print("== %s / %s: sigma %s" % (name, layer["name"], sigma_line(block)))
            for warning in warnings_of(block):
                print("   warning: " + warning)
            print("frame " + " ".join("%9s" % n[:9] for n in names))
            for frame, alphas in table:
                print("%5d " % frame + " ".join("%9.3f" % a for a in alphas))

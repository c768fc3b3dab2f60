#!/usr/bin/env python3
"""Generates the three bundled examples of Roberts & Mallett §IV into assets/.

    scripts/make_examples.py            # (re)writes assets/ball, assets/walk, assets/punch
    scripts/make_examples.py --report   # also prints each layer's σ and α over the shot
    scripts/make_examples.py --check    # writes nothing; exit 1 if any file differs
    ... --squashpose PATH               # the squashpose command to check with

Everything is built from code (no hand-edited files) so that a change of idea
is a change here, and the bytes are reproducible: numbers are rounded to six
decimals before they are written, so the output does not depend on the last
bit of a platform's sin/cos. Python 3 standard library only; the pieces are in
scripts/examples/ (one module per example, the text and the geometry they
share, and the report).

The examples are checked with squashpose's own outputs — `squashpose inspect`
and the weights a bake writes as CSV (scripts/examples/report.py) — never with
a second implementation of the rig. Without a squashpose command (--squashpose,
$SQUASHPOSE_CLI, build/cli/squashpose or PATH) only the bytes are compared.

The examples:
  ball/   a bouncing ball: squash & stretch on (vertical velocity, speed and
          acceleration, a new layer's pose space) taught on the first bounce only, plus a secondary wobble on
          (time since contact, speed).
  walk/   a small creature walking in place (per-vertex animation): squash at
          each weight shift, stretch before and after it, on the right hand's
          X/Z position, which tells a left step from a right step.
  punch/  a forearm and fist punching (transform animation) on a 5x3x3
          Bernstein lattice: null, inflate while drawing back, null, stretch
          while gaining momentum, squash as it slows.
"""

import os
import sys

sys.dont_write_bytecode = True  # the package beside this script stays free of caches

from examples import text  # noqa: E402
from examples.ball import make_ball
from examples.punch import make_punch
from examples.report import CheckFailed, check_and_report, find_squashpose
from examples.settings import ASSETS, ROOT
from examples.walk import WALK_FRAMES, make_walk


def parse(argv):
    options = {"report": False, "check": False, "squashpose": None}
    args = list(argv)
    while args:
        a = args.pop(0)
        if a in ("--report", "--check"):
            options[a[2:]] = True
        elif a == "--squashpose" and args:
            options["squashpose"] = args.pop(0)
        else:
            return None
    return options


def main(argv):
    options = parse(argv)
    if options is None:
        print(__doc__.strip().splitlines()[0])
        print("usage: scripts/make_examples.py [--report] [--check] [--squashpose PATH]")
        return 2
    text.CHECK_ONLY = options["check"]
    make_ball()
    make_walk()
    make_punch()
    if text.CHECK_ONLY:
        for path in text.DIFFERENT:
            print("make_examples: differs from what the script writes: " + os.path.relpath(path, ROOT))
        if text.DIFFERENT:
            return 1
        print("make_examples: assets are up to date")
    else:
        print("make_examples: wrote assets/ball, assets/walk (%d frames), assets/punch"
              % (WALK_FRAMES[1] - WALK_FRAMES[0] + 1))
    squashpose = find_squashpose(options["squashpose"])
    if squashpose is None:
        if options["report"] or options["squashpose"]:
            print("make_examples: no squashpose command (give --squashpose PATH)")
            return 2
        print("make_examples: no squashpose command found: the examples' weights were not checked")
        return 0
    scenes = [os.path.join(ASSETS, name, name + ".json") for name in ("ball", "walk", "punch")]
    try:
        check_and_report(squashpose, scenes, options["report"])
    except CheckFailed as e:
        print("make_examples: " + str(e))
        return 1
    print("make_examples: squashpose inspect accepts the examples; every exact layer gives its instances "
          "alpha 1 on their own frames")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

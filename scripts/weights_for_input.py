#!/usr/bin/python3
"""Writes a copy of an EDENet weights file declared for another input: the same tensors, the
preprocessing (and column spacing) changed as given. The C++ engine and the evaluation
refuse windows whose preprocessing differs from what the weights declare, so weights run on
another antenna's input (e.g. a 300 MHz unit's shallower depth crop and a background
removal, chosen on the new site's own lines as the baselines' input is) need such a file.
depth_bins is the model's input height and cannot change. The new file's meta records the
source's fingerprint and the changes; it gets its own fingerprint, so a map built with the
source refuses it. The C++ engine reads the new file and runs it on one blank window before
it is put in place (the engine validates every preprocessing value, naming the key).

Usage: weights_for_input.py IN.edenet OUT.edenet --set KEY=VALUE [--set KEY=VALUE ...]
  e.g. weights_for_input.py config/weights/edenet_real_v1.edenet seal.edenet \\
           --set crop_end_ns=40 --set background_window=300
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

from edenet_localization.atomic import atomic_path
from edenet_localization.defaults import package_root
from edenet_localization.edenet.weights_io import read_weights, redeclare_input
from edenet_localization.evaluation.data import TOOLS, tool


def engine(build):
    """The C++ edenet_forward: of `build` if given, else the package's build folder's, else
    the one installed beside this script (rosrun)."""
    if build is None and not os.path.isdir(os.path.join(package_root(), "build", TOOLS)):
        return os.path.join(os.path.dirname(os.path.abspath(__file__)), "edenet_forward")
    return tool(build or os.path.join(package_root(), "build"), "edenet_forward")


def verified_by_engine(path, build, name):
    """Raises naming the fault if the C++ engine refuses `path` (or cannot run it once);
    `name` stands for `path` in the message (the target the user named)."""
    header, _ = read_weights(path)
    with tempfile.TemporaryDirectory() as tmp:
        blank, out = os.path.join(tmp, "blank.bin"), os.path.join(tmp, "out.bin")
        np.zeros(int(np.prod(header["input_shape"])), dtype="<f4").tofile(blank)
        r = subprocess.run([engine(build), path, blank, out], capture_output=True, text=True)
        if r.returncode != 0:
            raise ValueError((r.stderr.strip().splitlines() or [f"exit {r.returncode}"])[-1].replace(path, name))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    p.add_argument("src", metavar="IN.edenet")
    p.add_argument("dst", metavar="OUT.edenet")
    p.add_argument("--set", action="append", required=True, dest="sets", metavar="KEY=VALUE",
                   help="a preprocessing key of config/localizer.yaml, or window_spacing_m")
    p.add_argument("--build", default=None,
                   help="catkin build folder with edenet_forward [the package's build/, else the installed one]")
    a = p.parse_args(argv)
    changes = {}
    for kv in a.sets:
        key, sep, value = kv.partition("=")
        if not sep or not key or not value:
            p.error(f"--set {kv}: expected KEY=VALUE")
        changes[key] = value
    if a.src == a.dst:
        p.error("OUT must differ from IN (the source is evidence of what the copy came from)")
    try:
        with atomic_path(a.dst) as tmp:  # the target appears only once the engine took it
            fp = redeclare_input(a.src, tmp, changes)
            verified_by_engine(tmp, a.build, a.dst)
    except (OSError, ValueError) as e:
        print(f"weights_for_input: {e}", file=sys.stderr)
        return 1
    print(f"{a.dst}: fingerprint {fp}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

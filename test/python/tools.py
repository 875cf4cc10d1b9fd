"""Finds the package's built tools in the devel space the tests run in."""
import importlib.util
import os

import pytest


def devel_tool(name):
    """Path of `name` from the first CMAKE_PREFIX_PATH entry that has it; fails (not skips)."""
    candidates = [os.path.join(prefix, "lib", "edenet_localization", name)
                  for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep) if prefix]
    for path in candidates:
        if os.access(path, os.X_OK):
            return path
    pytest.fail(f"{name} not found in the devel space (looked in: {', '.join(candidates) or '<none>'}); "
                "run the tests through build/devel/env.sh after `make build`")


def build_dir():
    """The catkin build folder of the devel space the tests run in, for the tools that take
    --build and the install test: $EDENET_BUILD_DIR (run_tests.sh sets it), else the one of
    the devel space that holds the package's tools (make build's <build>/devel link or
    <build>-devel, catkin_make's <workspace>/devel beside <workspace>/build). Never another
    build's: the sanitizer build's tests must run its own instrumented binaries."""
    devel = os.path.dirname(os.path.dirname(os.path.dirname(devel_tool("edenet_forward"))))
    candidates = [os.environ.get("EDENET_BUILD_DIR", ""), os.path.dirname(devel),
                  devel[:-len("-devel")] if devel.endswith("-devel") else "",
                  os.path.join(os.path.dirname(devel), "build")]
    for c in candidates:
        if c and os.path.isfile(os.path.join(c, "CMakeCache.txt")):
            return c
    pytest.fail(f"no build folder found (looked in: {', '.join(c for c in candidates if c)}); "
                "run through scripts/run_tests.sh or set EDENET_BUILD_DIR")


def load_script(path):
    """A script of scripts/ imported as a module (its functions tested without a subprocess)."""
    spec = importlib.util.spec_from_file_location(os.path.splitext(os.path.basename(path))[0], path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module

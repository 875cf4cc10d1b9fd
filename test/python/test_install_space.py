"""The install space works on its own: the existing build is installed into a temporary
folder, and from there alone (a clean environment that sources only its setup.bash; the
source tree and the devel space on no path) every library, tool, Python module, launch and
config file is present, each binary finds its libraries, `rosrun edenet_localization <tool>
--help` works for every C++ and Python tool, and a short simulated survey goes through
gpr_simulate, build_map (the default weights), localize_bag and score_replay.py.

catkin bakes the configured CMAKE_INSTALL_PREFIX into its setup files and setup.py's install,
so `cmake --install --prefix` cannot move them: the install is staged with DESTDIR, which
every rule honours, and the staged prefix is as relocatable as catkin makes it."""
import json
import os
import pathlib
import re
import subprocess
import types

import pytest

from tools import build_dir, devel_tool

ROOT = pathlib.Path(__file__).resolve().parents[2]
PKG = "edenet_localization"
LIBRARIES = ["edenet_util", "edenet_core", "edenet_geo", "edenet_map", "edenet_model", "edenet_io", "edenet_sim",
             "edenet_localize", "edenet_ros", "edenet_offline", "edenet_localization_nodelet"]
CPP_TOOLS = ["build_map", "localize_bag", "export_windows", "import_gpr", "export_gpr", "gpr_simulate",
             "edenet_forward"]
EXECUTABLES = CPP_TOOLS + ["localizer_node", "trace_adapter_node"]
# scripts/ that are for the source tree only (make soak, run_tests.sh), not installed.
SOURCE_TREE_SCRIPTS = {"soak.py", "summarize_test_results.py"}
PYTHON_TOOLS = sorted(p.name for p in (ROOT / "scripts").glob("*.py") if p.name not in SOURCE_TREE_SCRIPTS)


@pytest.fixture(scope="module")
def install(tmp_path_factory):
    """The staged install space (prefix), a working folder, and run(script): bash in the clean
    environment with the install space's setup.bash sourced, in the working folder."""
    build = pathlib.Path(build_dir())
    devel_tool("build_map")  # the build exists
    stage = tmp_path_factory.mktemp("install")
    cache = (build / "CMakeCache.txt").read_text()
    prefix = stage / re.search(r"^CMAKE_INSTALL_PREFIX:PATH=(.*)$", cache, re.M).group(1).lstrip("/")
    r = subprocess.run(["cmake", "--install", str(build)], env=dict(os.environ, DESTDIR=str(stage)),
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    work = stage / "work"
    (work / "ros_home").mkdir(parents=True)
    # Only what a fresh login has; the sanitizer settings of make sanitize carried over.
    env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", str(work)), "ROS_HOSTNAME": "localhost",
           "ROS_HOME": str(work / "ros_home")}
    env.update({k: v for k, v in os.environ.items() if k.endswith("SAN_OPTIONS")})

    def run(script, timeout=120):
        return subprocess.run(["env", "-i", *[f"{k}={v}" for k, v in env.items()], "bash", "-c",
                               f"source {prefix}/setup.bash; set -e; cd {work}; {script}"],
                              capture_output=True, text=True, timeout=timeout)
    return types.SimpleNamespace(prefix=prefix, work=work, run=run)


def test_everything_is_installed(install):
    prefix = install.prefix
    share, lib = prefix / "share" / PKG, prefix / "lib"
    missing = [f"lib{name}.so" for name in LIBRARIES if not (lib / f"lib{name}.so").is_file()]
    missing += [t for t in EXECUTABLES + PYTHON_TOOLS if not os.access(lib / PKG / t, os.X_OK)]
    for folder in ("launch", "config", "msg"):  # weights included (config/weights)
        missing += [str(p.relative_to(ROOT)) for p in (ROOT / folder).rglob("*")
                    if p.is_file() and not (share / p.relative_to(ROOT)).is_file()]
    missing += [f for f in ("package.xml", "nodelet_plugins.xml") if not (share / f).is_file()]
    python = lib / "python3" / "dist-packages" / PKG
    missing += [str(p.relative_to(ROOT)) for p in (ROOT / "src" / PKG).rglob("*.py")
                if not (python / p.relative_to(ROOT / "src" / PKG)).is_file()]
    missing += [str(m) for m in ("msg/_GprScan.py", "msg/__init__.py") if not (python / m).is_file()]
    missing += [h for h in ("GprScan.h", "offline/tool_options.hpp") if not (prefix / "include" / PKG / h).is_file()]
    assert not missing, f"not installed into {prefix}: {missing}"


def test_every_binary_finds_its_libraries_in_the_install_space(install):
    """No LD_LIBRARY_PATH (not even setup.bash's): the installed RPATH alone."""
    prefix = install.prefix
    binaries = [prefix / "lib" / PKG / t for t in EXECUTABLES] + [prefix / "lib" / f"lib{n}.so" for n in LIBRARIES]
    for binary in binaries:
        r = subprocess.run(["env", "-i", "ldd", str(binary)], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        assert "not found" not in r.stdout, f"{binary}:\n{r.stdout}"
        ours = [line for line in r.stdout.splitlines() if "libedenet_" in line]
        assert all(str(prefix / "lib") in line for line in ours), f"{binary} loads libraries from elsewhere:\n{r.stdout}"


def test_the_environment_is_the_install_space_alone(install):
    """The package, its Python module and messages, its nodelet plugin and its launch files
    are found in the install space, and nothing of the source tree or the devel space is
    on a path."""
    prefix, run = install.prefix, install.run
    share = prefix / "share" / PKG
    r = run("rospack find edenet_localization; "
            "python3 -c 'import edenet_localization.msg as m; print(m.__file__, m.GprScan._type)'; "
            "rospack plugins --attrib=plugin nodelet | grep edenet_localization; "
            "roslaunch --files edenet_localization localizer.launch map:=/nonexistent.h5; "
            "echo $PATH:$PYTHONPATH:$LD_LIBRARY_PATH:$CMAKE_PREFIX_PATH:${ROS_PACKAGE_PATH:-}")
    assert r.returncode == 0, r.stdout + r.stderr
    lines = r.stdout.splitlines()
    assert lines[0] == str(share)
    assert lines[1].startswith(str(prefix)) and lines[1].endswith(" edenet_localization/GprScan"), lines[1]
    assert lines[2].split() == [PKG, str(share / "nodelet_plugins.xml")]
    launch_files = lines[3:-1]
    assert launch_files and all(f.startswith(str(share / "launch")) for f in launch_files), launch_files
    paths = lines[-1].replace(str(prefix), "<install>")
    for other in (str(ROOT), os.path.realpath(build_dir()), os.path.realpath(os.path.join(build_dir(), "devel"))):
        assert other not in paths, f"{other} is on a path: {paths}"


def test_rosrun_help_works_for_every_tool(install):
    tools = CPP_TOOLS + PYTHON_TOOLS
    # Both cores: the Python tools spend their time importing numpy / torch.
    r = install.run("printf '%s\\n' " + " ".join(tools) + " | xargs -P 2 -I{} sh -c "
            "'rosrun edenet_localization {} --help > {}.help 2>&1; echo \"{} $?\"'", timeout=240)
    assert r.returncode == 0, r.stderr
    codes = dict(line.split() for line in r.stdout.splitlines())
    failed = {t: codes.get(t) for t in tools if codes.get(t) != "0"}
    assert not failed, "rosrun <tool> --help failed: " + "".join(
        f"\n{t} (exit {c}):\n{(install.work / (t + '.help')).read_text()[-1500:]}" for t, c in failed.items())
    for tool in tools:
        usage = (install.work / (tool + ".help")).read_text()
        assert "usage: " in usage and "--help" in usage, f"{tool}:\n{usage}"


def test_a_short_survey_runs_from_the_install_space(install):
    run = install.run
    sim = "rosrun edenet_localization gpr_simulate --world-seed 3 --sensor grounded --quiet"
    r = run(f"{sim} --run-seed 1 --start 50 --length 80 --out map.bag; "
            f"{sim} --run-seed 9 --start 60 --length 50 --out query.bag; "
            "rosrun edenet_localization build_map --bag map.bag --out map.h5 --utm-zone 19N --quiet; "
            "rosrun edenet_localization localize_bag --map map.h5 --bag query.bag --out est.csv --quiet; "
            "rosrun edenet_localization score_replay.py est.csv --json score.json > /dev/null; cat score.json",
            timeout=240)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    score = json.loads(r.stdout[r.stdout.index("{"):])
    assert score["outputs"] > 200 and score["fraction_localized"] > 0.5, score

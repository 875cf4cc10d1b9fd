"""Every C++ tool's command line follows one convention: --help / -h prints a usage naming
each of its options and exits 0; an unknown flag, a missing value or a stray argument is
named on stderr with the usage, exit 2; a shared flag reads the same in every tool."""
import re
import subprocess

import pytest

from tools import devel_tool

# The flags the tools over survey bags share (ToolOptions::addCommon).
COMMON = ["--config", "--overlay", "--set", "--scan-topic", "--odom-topic", "--pose-topic", "--fix-topic",
          "--quiet"]
# Each tool's flags and positional arguments: every one its callers use (tests, scripts,
# launch files, docs) must stay listed.
OPTIONS = {
    "build_map": ["--bag", "--bags", "--out", "--weights", "--extend", "--utm-zone", "--stride", "--stride-m",
                  "--validate-only", "--max-scan-gap-s", "--max-fix-gap-s", "--index-type", "--index-trees",
                  "--index-checks", "--index-branching", "--index-iterations"] + COMMON,
    "localize_bag": ["--map", "--bag", "--out", "--weights"] + COMMON,
    "export_windows": ["--bag", "--out", "--references"] + COMMON,
    "import_gpr": ["INPUT", "--format", "--out", "--frame-id", "--start-time", "--trace-rate",
                   "--sample-interval-ns", "--channel-spacing", "--channel", "--speed", "--keep-header-samples",
                   "--positions", "--line-origin", "--line-azimuth", "--trace-spacing", "--reversed",
                   "--line-length", "--crs", "--no-positions", "--odometry-from-positions", "--grid",
                   "--line-spacing", "--reversed-lines"],
    "export_gpr": ["IN.bag", "OUT_DIR"],
    "gpr_simulate": ["--out", "--live", "--world-seed", "--route-length", "--run-seed", "--sensor", "--condition",
                     "--gps", "--lane-offset", "--lane", "--speed", "--speed-variation", "--start", "--length",
                     "--epoch", "--no-noise", "--world-csv", "--quiet"],
    "edenet_forward": ["WEIGHTS", "INPUT", "OUTPUT", "--stream", "--dump"],
}


def run(tool, *args):
    return subprocess.run([devel_tool(tool), *args], capture_output=True, text=True, timeout=60)


def mentions(text, name):
    """`name` as a whole word: --stride is not found in --stride-m."""
    return re.search(r"(?<![\w-])" + re.escape(name) + r"(?![\w-])", text) is not None


def descriptions(usage):
    """Flag -> its description in a usage, the wrapped lines joined."""
    found, current = {}, None
    for line in usage.splitlines():
        m = re.match(r"  (?:-\w \[ )?(--[\w-]+)(?: \])?(?: \S+)?(?: \(=\S*\))?\s+(.*)", line)
        if m:
            current = m.group(1)
            found[current] = m.group(2).split()
        elif current and line.startswith("      ") and line.strip():
            found[current] += line.split()
        else:
            current = None
    return {flag: " ".join(words) for flag, words in found.items()}


@pytest.mark.parametrize("tool", sorted(OPTIONS))
@pytest.mark.parametrize("flag", ["--help", "-h"])
def test_help_prints_every_option_and_exits_0(tool, flag):
    r = run(tool, flag)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    first, usage_line = r.stdout.splitlines()[:2]
    assert first.startswith(f"{tool}: ") and len(first) > len(tool) + 10  # the one-line description
    assert usage_line.startswith(f"usage: {tool} ")
    missing = [o for o in OPTIONS[tool] if not mentions(r.stdout, o)]
    assert not missing, f"{tool} --help does not mention {missing}:\n{r.stdout}"


@pytest.mark.parametrize("tool", sorted(OPTIONS))
def test_an_unknown_flag_is_named_with_the_usage_and_exits_2(tool):
    r = run(tool, "--no-such-flag")
    assert r.returncode == 2
    assert "--no-such-flag" in r.stderr.splitlines()[0] and f"usage: {tool} " in r.stderr
    assert r.stdout == ""


@pytest.mark.parametrize("tool, args, named", [
    ("build_map", ["--bag"], "--bag"),                        # a value missing
    ("gpr_simulate", ["--out", "x.bag", "--length", "far"], "--length"),  # not a number
    ("export_windows", ["--out", "x.h5"], "--bag"),           # a required flag missing
    ("localize_bag", ["--bag", "q.bag", "--out", "o.csv", "--set", "window_length"], "--set"),
    ("export_gpr", ["in.bag"], "OUT_DIR"),                    # a positional argument missing
    ("edenet_forward", ["w", "in", "out", "extra"], "extra"),  # one too many
    ("build_map", ["--bag", "a.bag", "--out", "m.h5", "--stride-m", "0"], "--stride"),  # the older name
])
def test_a_bad_argument_is_named_and_exits_2(tool, args, named):
    r = run(tool, *args)
    assert r.returncode == 2, r.stderr
    assert named in r.stderr.splitlines()[0], r.stderr
    assert f"usage: {tool} " in r.stderr


def test_ros_remapping_arguments_are_skipped():
    """roslaunch appends __name:= / __log:=: not a usage error (the run fails on the bag)."""
    r = run("export_gpr", "/nonexistent.bag", "/nonexistent_out", "__name:=export", "__log:=/tmp/x.log")
    assert r.returncode == 1 and "/nonexistent.bag" in r.stderr, r.stderr


def test_a_shared_flag_reads_the_same_in_every_tool():
    texts = {tool: descriptions(run(tool, "--help").stdout) for tool in OPTIONS}
    for flag in COMMON + ["--weights", "--help"]:
        seen = {tool: d[flag] for tool, d in texts.items() if flag in d}
        assert len(seen) >= 2 and len(set(seen.values())) == 1, f"{flag}: {seen}"


def test_usage_lines_show_optional_flags_as_optional():
    """build_map's --weights and localize_bag's --map default to the config's keys."""
    for tool, optional in (("build_map", "--weights"), ("localize_bag", "--map")):
        usage_line = run(tool, "--help").stdout.splitlines()[1]
        assert not mentions(re.sub(r"\[[^]]*\]", "", usage_line), optional), usage_line

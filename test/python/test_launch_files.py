"""Every shipped launch file parses, resolves its arguments and names the nodes it starts
(the rostests run localizer.launch for real; this catches the others' typos)."""
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXPECTED = {
    "localizer.launch": {"/gpr_manager", "/localizer"},
    "simulator.launch": {"/gpr_simulate"},
    "build_map.launch": {"/build_map"},
    "gpr_driver_bridge.launch": {"/gpr_manager", "/trace_adapter", "/localizer"},
}
REQUIRED_ARGS = {"localizer.launch": ["map:=/maps/any.h5"],  # arguments without a default
                 "gpr_driver_bridge.launch": ["map:=/maps/any.h5", "sample_interval_ns:=0.1"]}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_launch_file_resolves(name):
    r = subprocess.run(["roslaunch", "--nodes", os.path.join(ROOT, "launch", name), *REQUIRED_ARGS.get(name, [])],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert set(r.stdout.split()) == EXPECTED[name]


def test_every_launch_file_is_covered():
    shipped = {f for f in os.listdir(os.path.join(ROOT, "launch")) if f.endswith(".launch")}
    assert shipped == set(EXPECTED)


def test_standalone_localizer_is_one_node():
    r = subprocess.run(["roslaunch", "--nodes", os.path.join(ROOT, "launch", "localizer.launch"),
                        "standalone:=true", *REQUIRED_ARGS["localizer.launch"]], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["/localizer"]


def test_rviz_starts_only_when_asked():
    launch = os.path.join(ROOT, "launch", "localizer.launch")
    r = subprocess.run(["roslaunch", "--nodes", launch, "rviz:=true", *REQUIRED_ARGS["localizer.launch"]],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert set(r.stdout.split()) == EXPECTED["localizer.launch"] | {"/rviz"}
    # The node's arguments and remaps as roslaunch resolves them (rviz itself need not be installed).
    import roslaunch.config
    argv = ["rviz:=true", "name:=gpr", *REQUIRED_ARGS["localizer.launch"]]
    config = roslaunch.config.load_config_default([(launch, argv)], None)
    rviz = next(n for n in config.nodes if n.name == "rviz")
    assert rviz.args.split() == ["-d", os.path.join(ROOT, "config", "localizer.rviz")]
    assert ["localizer/particlecloud", "gpr/particlecloud"] in rviz.remap_args
    assert ["localizer/map_entries", "gpr/map_entries"] in rviz.remap_args


def test_localizer_without_a_map_is_refused_by_name():
    r = subprocess.run(["roslaunch", "--nodes", os.path.join(ROOT, "launch", "localizer.launch")],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "map" in r.stderr + r.stdout


def test_overlay_replaces_only_its_keys():
    import yaml
    launch = os.path.join(ROOT, "launch", "localizer.launch")
    overlay = os.path.join(ROOT, "config", "localizer_cmu.yaml")

    def params(*extra):
        r = subprocess.run(["roslaunch", "--dump-params", launch, *REQUIRED_ARGS["localizer.launch"], *extra],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        return yaml.safe_load(r.stdout)

    base, cmu = params(), params(f"overlay:={overlay}")
    with open(overlay) as f:
        wanted = yaml.safe_load(f)
    assert wanted, "the overlay sets nothing"
    for key, value in wanted.items():
        assert cmu[f"/localizer/{key}"] == value
        assert base[f"/localizer/{key}"] != value, f"{key}: the overlay repeats the default"
    untouched = {k for k in base if k.rsplit("/", 1)[-1] not in wanted}
    assert untouched and all(cmu[k] == base[k] for k in untouched)


def test_second_overlay_goes_over_the_first():
    import yaml
    launch = os.path.join(ROOT, "launch", "localizer.launch")
    real, fused = (os.path.join(ROOT, "config", f) for f in ("localizer_real.yaml", "localizer_real_fused.yaml"))
    r = subprocess.run(["roslaunch", "--dump-params", launch, *REQUIRED_ARGS["localizer.launch"],
                        f"overlay:={real}", f"overlay2:={fused}"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    got = yaml.safe_load(r.stdout)
    with open(real) as f:
        first = yaml.safe_load(f)
    with open(fused) as f:
        second = yaml.safe_load(f)
    assert second["descriptor_dec_weight"] == 0.8
    for key, value in second.items():  # the second wins where both set a key
        assert got[f"/localizer/{key}"] == value, key
    kept = [k for k in first if k not in second]
    assert kept and all(got[f"/localizer/{k}"] == first[k] for k in kept)
    assert set(first) & set(second), "the fused overlay replaces none of the real one's keys: the test shows nothing"


def test_bridge_feeds_the_adapter_into_the_localizer_in_one_manager():
    import roslaunch.config
    launch = os.path.join(ROOT, "launch", "gpr_driver_bridge.launch")
    argv = ["traces_topic:=/noggin/traces", "scan_topic:=bridge/scan", "channels:=2", "channel_spacing_m:=0.1",
            *REQUIRED_ARGS["gpr_driver_bridge.launch"]]
    config = roslaunch.config.load_config_default([(launch, argv)], None)
    nodes = {n.name: n for n in config.nodes}
    adapter, localizer = nodes["trace_adapter"], nodes["localizer"]
    assert adapter.args.split()[:3] == ["load", "edenet_localization/TraceAdapterNodelet", "gpr_manager"]
    assert localizer.args.split()[:3] == ["load", "edenet_localization/LocalizerNodelet", "gpr_manager"]
    assert ["traces", "/noggin/traces"] in adapter.remap_args
    assert ["gpr/scan", "bridge/scan"] in adapter.remap_args and ["gpr/scan", "bridge/scan"] in localizer.remap_args
    params = {k: v.value for k, v in config.params.items()}
    assert params["/trace_adapter/sample_interval_ns"] == 0.1
    assert params["/trace_adapter/channels"] == 2 and params["/trace_adapter/channel_spacing_m"] == 0.1
    assert params["/trace_adapter/frame_id"] == "gpr_array" and params["/localizer/map"] == "/maps/any.h5"
    assert {"/trace_adapter/", "/localizer/"} <= set(config.clear_params)


def test_bridge_without_a_sample_interval_is_refused_by_name():
    r = subprocess.run(["roslaunch", "--nodes", os.path.join(ROOT, "launch", "gpr_driver_bridge.launch"),
                        "map:=/maps/any.h5"], capture_output=True, text=True)
    assert r.returncode != 0 and "sample_interval_ns" in r.stderr + r.stdout

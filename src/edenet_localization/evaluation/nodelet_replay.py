"""The online numbers from the real nodelet (evaluate.py --online nodelet): a private
roscore, the shipped localizer.launch (the nodelet in its own manager), `rosbag play` of
the query bag at its recorded rate (or a multiple), and scripts/localization_monitor.py
writing one row per output in localize_bag's CSV format, so online_metrics scores both
paths alike. What differs from localize_bag is what a vehicle adds: ROS transport,
the nodelet's input queue, and the wall clock (latency_ms is end to end here)."""
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
import xmlrpc.client

import rosbag
import yaml

from edenet_localization.defaults import package_root


# The nodelet's subscriptions belong to its manager's node (localizer.launch: gpr_manager).
LOCALIZER = ("/localizer", "/gpr_manager")


def _free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def merged_overlay(overlays, sets, path):
    """One yaml for the launch file's `overlay` arg: the overlay files in order, then the
    --set values (typed as yaml scalars, as the offline tools' --set types them)."""
    keys = {}
    for p in overlays:
        with open(p) as f:
            keys.update(yaml.safe_load(f) or {})
    for kv in sets:
        k, eq, v = kv.partition("=")
        if not eq:
            raise ValueError(f"--set takes key=value, got {kv!r}")
        keys[k] = yaml.safe_load(v) if v.strip() else ""
    with open(path, "w") as f:
        yaml.safe_dump(keys, f)
    return path


def _wait_for(predicate, what, timeout, procs):
    end = time.time() + timeout
    while time.time() < end:
        for name, p in procs:
            if p.poll() is not None:
                raise RuntimeError(f"{name} exited ({p.returncode}) while waiting for {what}")
        try:
            if predicate():
                return
        except (OSError, xmlrpc.client.Error):
            pass  # the master is not up yet
        time.sleep(0.2)
    raise RuntimeError(f"timed out after {timeout:.0f} s waiting for {what}")


def _subscribed(master, topic, node_prefix):
    """Whether a node whose name starts with `node_prefix` subscribes to `topic`."""
    _, subs, _ = master.getSystemState("/evaluate")[2]
    return any(t == topic and any(n.startswith(node_prefix) for n in nodes) for t, nodes in subs)


def _tail(path, n=15):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-n:])
    except OSError:
        return ""


def localize(build, map_file, weights, bag, out_csv, config, sets, overlays=(), rate=1.0):
    """Replays `bag` into the nodelet; writes `out_csv` (atomically). Raises RuntimeError
    naming the step that failed, with the tail of its log."""
    env_sh = os.path.join(build, "devel", "env.sh")
    work = tempfile.mkdtemp(prefix="nodelet_replay_")
    port = _free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", ROS_HOSTNAME="localhost",
               ROS_HOME=os.path.join(work, "ros_home"), PYTHONDONTWRITEBYTECODE="1")
    with rosbag.Bag(bag) as b:
        duration = b.get_end_time() - b.get_start_time()
    procs, logs = [], []

    def start(name, args):
        logs.append(open(os.path.join(work, name + ".log"), "w"))
        p = subprocess.Popen([env_sh] + args, env=env, stdout=logs[-1], stderr=subprocess.STDOUT,
                             start_new_session=True)
        procs.append((name, p))
        return p

    try:
        start("roscore", ["roscore", "-p", str(port)])
        master = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"])
        _wait_for(lambda: master.getSystemState("/evaluate")[0] == 1, "roscore", 30, procs)
        launch = ["roslaunch", os.path.join(package_root(), "launch", "localizer.launch"), f"map:={os.path.abspath(map_file)}",
                  f"weights:={os.path.abspath(weights)}", f"config:={os.path.abspath(config)}",
                  "scan_topic:=/gpr/scan", "odom_topic:=/odom"]
        if overlays or sets:
            launch.append("overlay:=" + merged_overlay(overlays, sets, os.path.join(work, "overlay.yaml")))
        localizer = start("localizer", launch)
        monitor = start("monitor", ["/usr/bin/python3", os.path.join(package_root(), "scripts", "localization_monitor.py"),
                                    "--csv", os.path.abspath(out_csv), "--idle", "5",
                                    "--timeout", str(duration / rate + 120)])
        # The bag starts only once the localizer (map loaded) and the monitor (anonymous) listen.
        _wait_for(lambda: all(_subscribed(master, t, n) for t, n in (
            ("/gpr/scan", LOCALIZER), ("/odom", LOCALIZER), ("/localization", ("/localization_monitor",)))),
            "the localizer and the monitor to subscribe", 120, procs)
        play = start("rosbag_play", ["rosbag", "play", "--quiet", "--delay", "1", "--rate", str(rate), bag])
        if play.wait() != 0:
            raise RuntimeError(f"rosbag play {bag} failed:\n{_tail(os.path.join(work, 'rosbag_play.log'))}")
        monitor_rc = monitor.wait(timeout=180)
        if localizer.poll() is not None:  # required="true": the launch ends when the localizer dies
            raise RuntimeError(f"the localizer exited ({localizer.returncode}) during the replay of {bag}:\n"
                               f"{_tail(os.path.join(work, 'localizer.log'))}")
        if monitor_rc != 0 or not os.path.exists(out_csv):
            raise RuntimeError(f"no localization output from the nodelet for {bag}:\n"
                               f"{_tail(os.path.join(work, 'localizer.log'))}{_tail(os.path.join(work, 'monitor.log'))}")
    finally:
        for _, p in reversed(procs):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGINT)
        for _, p in reversed(procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        for f in logs:
            f.close()
        shutil.rmtree(work, ignore_errors=True)
    return out_csv

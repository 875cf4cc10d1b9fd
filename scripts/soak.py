#!/usr/bin/python3
"""Soak: the shipped nodelet against a 1M-entry map, a query bag replayed in a loop at its
recorded rate for a set time, watched from outside.

Reports the manager's resident memory (start after the map loaded and the first estimate,
end, max, growth), estimates per sweep, the longest gap between estimates while sweeps
flow, sweeps lost in transport (played but never received) and rejected, and the window
resets by reason (each loop of the bag resets the window once: its stamps go back).

Usage (make soak): soak.py --build BUILD [--minutes 10] [--entries 1000000] [--json OUT]
"""
import argparse
import json
import os
import signal
import socket
import subprocess
import sys
import time
from edenet_localization.atomic import atomic_open

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def rss_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def manager_pid(name="gpr_manager"):
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            cmd = open(f"/proc/{pid}/cmdline", "rb").read().split(b"\0")
        except OSError:
            continue
        if b"manager" in cmd and any(c == f"__name:={name}".encode() for c in cmd):
            return int(pid)
    return None


def padded_map(build, entries):
    src = os.path.join(build, "test_data", "map.h5")
    out = os.path.join(build, "soak", f"map_{entries}.h5")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if not os.path.exists(out) or os.path.getmtime(out) < os.path.getmtime(src):
        tool = os.path.join(build, "devel", "lib", "edenet_localization", "pad_map")
        subprocess.run([os.path.join(build, "devel", "env.sh"), tool, "--map", src, "--out", out,
                        "--entries", str(entries)], check=True)
    return out


class Watch:
    """Counts sweeps and estimates as they arrive and keeps the latest diagnostics."""

    def __init__(self):
        import rospy
        from diagnostic_msgs.msg import DiagnosticArray
        from edenet_localization.msg import GprScan, Localization
        self.rospy = rospy
        self.sweeps = self.outputs = 0
        self.last_sweep = self.last_output = None
        self.longest_gap = 0.0
        self.diag = {}
        rospy.Subscriber("/gpr/scan", GprScan, self.on_sweep, queue_size=1000)
        rospy.Subscriber("/localization", Localization, self.on_output, queue_size=1000)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diag)

    def on_sweep(self, _):
        self.sweeps += 1
        self.last_sweep = time.monotonic()

    def on_output(self, _):
        now = time.monotonic()
        # A gap counts only while sweeps flow: the localizer cannot be late for input it never got.
        if self.last_output is not None and self.last_sweep is not None and now - self.last_sweep < 0.5:
            self.longest_gap = max(self.longest_gap, now - self.last_output)
        self.outputs += 1
        self.last_output = now

    def on_diag(self, msg):
        for s in msg.status:
            self.diag[s.name.split(": ", 1)[-1]] = {kv.key: kv.value for kv in s.values}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--minutes", type=float, default=10.0)
    ap.add_argument("--entries", type=int, default=1000000)
    ap.add_argument("--json", help="write the summary here too")
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    bag = os.path.join(build, "test_data", "query_rainy.bag")
    map_path = padded_map(build, a.entries)
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", ROS_HOSTNAME="localhost")
    os.environ.update(env)
    procs = []

    def start(cmd):
        p = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, start_new_session=True)
        procs.append(p)
        return p

    try:
        start(["roscore", "-p", str(port)])
        import rospy
        deadline = time.monotonic() + 30
        while True:
            try:
                rospy.get_master().getPid()
                break
            except Exception:
                if time.monotonic() > deadline:
                    sys.exit("soak: roscore did not come up")
                time.sleep(0.2)
        rospy.init_node("soak_watch", anonymous=True, disable_signals=True)
        watch = Watch()
        start(["roslaunch", os.path.join(ROOT, "launch", "localizer.launch"), f"map:={map_path}",
               "scan_topic:=/gpr/scan", "odom_topic:=/odom", "bond:=false"])
        t_load = time.monotonic()
        while manager_pid() is None or not watch.diag.get("Localization"):
            if time.monotonic() - t_load > 120:
                sys.exit("soak: the localizer did not come up within 120 s")
            time.sleep(0.5)
        pid = manager_pid()
        load_s = time.monotonic() - t_load
        player = start(["rosbag", "play", "--quiet", "--loop", bag])
        while watch.outputs == 0:
            if time.monotonic() - t_load > 180 or player.poll() is not None:
                sys.exit("soak: no estimate from the localizer")
            time.sleep(0.2)
        t0 = time.monotonic()
        rss = [rss_kb(pid)]
        sweeps0, outputs0 = watch.sweeps, watch.outputs
        watch.longest_gap = 0.0
        while time.monotonic() - t0 < a.minutes * 60:
            time.sleep(1.0)
            if player.poll() is not None or manager_pid() != pid:
                sys.exit("soak: the player or the manager stopped")
            rss.append(rss_kb(pid))
        # Stop the input, then wait out a diagnostics period: the localizer's counts and the
        # watch's then cover the same sweeps.
        os.killpg(player.pid, signal.SIGINT)
        player.wait(timeout=20)
        time.sleep(2.5)
        inp, win = watch.diag.get("GPR input", {}), watch.diag.get("Rolling window", {})
        rejected = {k[len("rejected "):]: int(v) for k, v in inp.items() if k.startswith("rejected ") and v != "0"}
        resets = {k[len("resets "):]: int(v) for k, v in win.items() if k.startswith("resets ") and v != "0"}
        sweeps = watch.sweeps - sweeps0
        summary = {
            "map": map_path, "entries": a.entries, "bag": bag, "minutes": a.minutes, "map_load_s": round(load_s, 1),
            "rss_mb": {"start": round(rss[0] / 1024, 1), "end": round(rss[-1] / 1024, 1),
                       "max": round(max(rss) / 1024, 1)},
            "rss_growth_percent": round(100.0 * (rss[-1] - rss[0]) / rss[0], 2),
            "sweeps_watched": sweeps, "estimates": watch.outputs - outputs0,
            "estimates_per_sweep": round((watch.outputs - outputs0) / max(1, sweeps), 4),
            "longest_estimate_gap_s": round(watch.longest_gap, 3),
            "sweeps_received_by_localizer": int(inp.get("received", 0)),
            "sweeps_played": watch.sweeps,
            "rejected": rejected, "window_resets": resets,
        }
        print(json.dumps(summary, indent=2))
        if a.json:
            with atomic_open(a.json) as f:
                json.dump(summary, f, indent=2)
    finally:
        for p in reversed(procs):
            try:
                os.killpg(p.pid, signal.SIGINT)
            except ProcessLookupError:
                pass
        for p in reversed(procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)


if __name__ == "__main__":
    main()

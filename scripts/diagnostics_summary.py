#!/usr/bin/python3
"""Watches the localizer's /diagnostics during a replay and prints what it saw.

Ends when the input has gone silent after data arrived (the bag finished: the localizer
reports the silence, or, on a bag's clock (use_sim_time), its diagnostics stop with the
clock), or after --timeout seconds. Exit status 1 when no sweep was ever accepted.
Usage: diagnostics_summary.py [--node localizer] [--timeout 300]
"""
import argparse
import sys
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

LEVELS = {DiagnosticStatus.OK: "OK", DiagnosticStatus.WARN: "WARN",
          DiagnosticStatus.ERROR: "ERROR", DiagnosticStatus.STALE: "STALE"}


class Watcher:
    def __init__(self, node):
        self.node = node
        self.latest = {}
        self.rates = []
        self.full_since = None
        self.last_wall = None  # wall time of the last diagnostics message

    def callback(self, msg):
        self.last_wall = time.time()
        for status in msg.status:
            if not status.name.startswith(self.node + ": "):
                continue
            name = status.name[len(self.node) + 2:]
            values = {kv.key: kv.value for kv in status.values}
            self.latest[name] = (status, values)
            if name == "GPR input" and float(values.get("input rate (Hz)", 0)) > 0:
                self.rates.append(float(values["input rate (Hz)"]))

    def value(self, status_name, key, default="n/a"):
        return self.latest.get(status_name, (None, {}))[1].get(key, default)

    def silent_after_data(self, quiet_s=3.0):
        entry = self.latest.get("GPR input")
        if entry is None or float(entry[1].get("received", 0)) <= 0:
            return False
        return entry[0].level == DiagnosticStatus.ERROR or time.time() - self.last_wall > quiet_s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--node", default="localizer", help="node/nodelet name in diagnostics")
    parser.add_argument("--timeout", type=float, default=300.0)
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("diagnostics_summary", anonymous=True)
    watcher = Watcher(args.node)
    rospy.Subscriber("/diagnostics", DiagnosticArray, watcher.callback, queue_size=50)
    start = time.time()
    while not rospy.is_shutdown() and time.time() - start < args.timeout:
        if watcher.silent_after_data():
            break
        time.sleep(0.2)

    v = watcher.value
    print(f"sweeps received   : {v('GPR input', 'received')}")
    print(f"sweeps accepted   : {v('GPR input', 'accepted')}")
    rejected = {k[len('rejected '):]: x for k, x in watcher.latest.get('GPR input', (None, {}))[1].items()
                if k.startswith("rejected ") and x not in ("0", "")}
    print(f"sweeps rejected   : {v('GPR input', 'rejected')} {rejected if rejected else ''}".rstrip())
    if watcher.rates:
        print(f"input rate (Hz)   : median {sorted(watcher.rates)[len(watcher.rates) // 2]:.1f}, "
              f"max {max(watcher.rates):.1f}")
    resets = {k[len('resets '):]: x for k, x in watcher.latest.get('Rolling window', (None, {}))[1].items()
              if k.startswith("resets ") and x not in ("0", "")}
    print(f"window resets     : {v('Rolling window', 'resets')} {resets if resets else ''}".rstrip())
    print(f"window fill (%)   : {v('Rolling window', 'window fill (%)')}")
    print(f"map               : {v('Localization', 'map entries')} entries, checksum "
          f"{v('Localization', 'map checksum')[:16]}")
    print(f"global searches   : {v('Localization', 'global searches')}")
    print(f"processing (ms)   : mean {v('Localization', 'processing mean (ms)')}, "
          f"max {v('Localization', 'processing max (ms)')} (last diagnostics period with sweeps)")
    accepted = float(v("GPR input", "accepted", "0"))
    return 0 if accepted > 0 else 1


if __name__ == "__main__":
    sys.exit(main())

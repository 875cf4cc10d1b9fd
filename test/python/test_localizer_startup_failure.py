"""A localizer that cannot start says why on the console, standalone or as a nodelet: a
user who launches it with a wrong map path reads the reason, not only roslaunch's
"REQUIRED process has died"."""
import os
import socket
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REASON = "map file /no/such.h5: cannot be read"


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("standalone", ["true", "false"])
def test_a_missing_map_is_named_in_a_fatal_message(standalone, tmp_path):
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", ROS_HOSTNAME="localhost",
               ROS_HOME=str(tmp_path))
    r = subprocess.run(["roslaunch", "-p", str(port), os.path.join(ROOT, "launch", "localizer.launch"),
                        "map:=/no/such.h5", f"standalone:={standalone}"],
                       capture_output=True, text=True, env=env, timeout=90)
    out = r.stdout + r.stderr
    assert "REQUIRED process" in out, out[-3000:]  # the launch ended because the localizer did
    fatal = [line for line in out.splitlines() if "[FATAL]" in line and REASON in line]
    assert fatal, out[-3000:]

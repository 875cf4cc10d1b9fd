"""scripts/install_deps.sh covers every dependency package.xml declares, and --check works."""
import pathlib
import re
import subprocess
import xml.etree.ElementTree as ET

ROOT = pathlib.Path(__file__).resolve().parents[2]

# rosdep key in package.xml -> the Debian 12 package that provides it
ROSDEP_TO_DEBIAN = {
    "catkin": "catkin", "message_generation": "ros-message-generation",
    "message_runtime": "ros-message-runtime", "roscpp": "libroscpp-dev", "roslib": "libroslib-dev",
    "nodelet": "libnodeletlib-dev", "pluginlib": "pluginlib-dev", "rosbag": "librosbag-dev",
    "std_msgs": "ros-std-msgs", "geometry_msgs": "ros-geometry-msgs",
    "sensor_msgs": "ros-sensor-msgs", "nav_msgs": "ros-nav-msgs",
    "diagnostic_msgs": "ros-diagnostic-msgs", "diagnostic_updater": "libdiagnostic-updater-dev",
    "tf2": "libtf2-ros-dev", "tf2_ros": "libtf2-ros-dev",
    "tf2_geometry_msgs": "libtf2-geometry-msgs-dev", "std_srvs": "libstd-srvs-dev",
    "topic_tools": "libtopic-tools-dev", "tf2_msgs": "python3-tf2-msgs", "eigen": "libeigen3-dev",
    "boost": "libboost-program-options-dev", "libflann-dev": "libflann-dev",
    "libgeographic-dev": "libgeographiclib-dev", "libhdf5-dev": "libhdf5-dev",
    "libssl-dev": "libssl-dev", "yaml-cpp": "libyaml-cpp-dev", "nlohmann-json-dev": "nlohmann-json3-dev",
    "roslaunch": "python3-roslaunch", "rospy": "python3-rospy", "python3-rospkg": "python3-rospkg",
    "python3-yaml": "python3-yaml", "python3-numpy": "python3-numpy", "python3-matplotlib": "python3-matplotlib",
    "python3-h5py": "python3-h5py",
    "rostest": "python3-rostest", "gtest": "libgtest-dev", "python3-pytest": "python3-pytest",
}


def listed_packages():
    text = (ROOT / "scripts" / "install_deps.sh").read_text()
    block = re.search(r"PACKAGES=\((.*?)\n\)", text, re.S).group(1)
    lines = [line.split("#", 1)[0] for line in block.splitlines()]
    return set(" ".join(lines).split())


def test_every_package_xml_dependency_is_installed_by_the_script():
    tree = ET.parse(ROOT / "package.xml")
    keys = {e.text.strip() for e in tree.getroot()
            if e.tag.endswith("depend") and e.text}
    listed = listed_packages()
    unmapped = keys - ROSDEP_TO_DEBIAN.keys()
    assert not unmapped, f"package.xml keys without a Debian mapping here: {unmapped}"
    missing = {k: ROSDEP_TO_DEBIAN[k] for k in keys if ROSDEP_TO_DEBIAN[k] not in listed}
    assert not missing, f"install_deps.sh lacks {missing}"


def test_check_mode_reports_present_and_fails_on_a_missing_package(tmp_path):
    script = ROOT / "scripts" / "install_deps.sh"
    ok = subprocess.run([str(script), "--check"], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stdout + ok.stderr
    assert "packages present" in ok.stdout
    # A copy of the script with a package that does not exist must name it and fail.
    fake = tmp_path / "install_deps.sh"
    fake.write_text(script.read_text().replace("PACKAGES=(", "PACKAGES=(\n  edenet-no-such-package", 1))
    fake.chmod(0o755)
    bad = subprocess.run([str(fake), "--check"], capture_output=True, text=True)
    assert bad.returncode == 1
    assert "edenet-no-such-package" in bad.stdout

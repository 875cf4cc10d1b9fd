"""package.xml declares exactly what the package uses: each dependency it declares is used
(a C++ include, a Python import, a CMake package, a launch file's node), and each use is
declared, under its rosdep key (rosdistro's base.yaml / python.yaml)."""
import ast
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

ROOT = pathlib.Path(__file__).resolve().parents[2]
PKG = "edenet_localization"
ROS_PACKAGES = {"roscpp", "roslib", "nodelet", "pluginlib", "rosbag", "std_msgs", "geometry_msgs", "sensor_msgs",
                "nav_msgs", "diagnostic_msgs", "diagnostic_updater", "tf2", "tf2_ros", "tf2_geometry_msgs",
                "tf2_msgs", "std_srvs", "topic_tools", "rospy", "rostest", "roslaunch", "message_generation",
                "message_runtime", "catkin"}

# What each use is provided by: include path or its first folder, Python module, CMake package.
CPP_INCLUDES = {"ros/package.h": "roslib", "ros": "roscpp", "Eigen": "eigen", "boost": "boost",
                "flann": "libflann-dev", "GeographicLib": "libgeographic-dev", "hdf5.h": "libhdf5-dev",
                "gtest": "gtest", "openssl": "libssl-dev", "yaml-cpp": "yaml-cpp", "nlohmann": "nlohmann-json-dev"}
PYTHON_MODULES = {"rospkg": "python3-rospkg", "yaml": "python3-yaml", "numpy": "python3-numpy",
                  "matplotlib": "python3-matplotlib", "h5py": "python3-h5py", "pytest": "python3-pytest"}
CMAKE_PACKAGES = {"Eigen3": "eigen", "Boost": "boost", "flann": "libflann-dev", "GeographicLib": "libgeographic-dev",
                  "HDF5": "libhdf5-dev", "OpenSSL": "libssl-dev", "yaml-cpp": "yaml-cpp",
                  "nlohmann_json": "nlohmann-json-dev"}
# Uses that are no dependency to declare, and why.
NOT_DECLARED = {
    "torch": "PyTorch has no rosdep key (package.xml says how to install it)",
    "benchmark": "make bench only: find_package(benchmark QUIET)",
    **{h: "the C library / compiler" for h in ("sys", "unistd.h", "fcntl.h", "signal.h", "stdlib.h", "time.h",
                                                "cpuid.h", "immintrin.h")},
}


def key_of(name, table):
    """The rosdep key of one use; None for a use that declares nothing; raises if unknown."""
    if name in NOT_DECLARED or name == PKG:
        return None
    if name in table:
        return table[name]
    if name in ROS_PACKAGES:
        return name
    raise AssertionError(f"'{name}' is used but not mapped to a rosdep key here: declare it in package.xml "
                         "and add it to this test (or to NOT_DECLARED, saying why)")


def cpp_uses():
    uses = set()
    for path in [*ROOT.glob("src/**/*.[ch]pp"), *ROOT.glob("include/**/*.hpp"), *ROOT.glob("test/**/*.[ch]pp"),
                 *ROOT.glob("bench/*.cpp")]:
        for header in re.findall(r"^\s*#include\s*<([^>]+)>", path.read_text(), re.M):
            if "/" in header or header.endswith(".h"):  # not the C++ standard library
                uses.add((header if header in CPP_INCLUDES else header.split("/")[0], path))
    return {(key_of(name, CPP_INCLUDES), path) for name, path in uses}


def python_uses():
    uses = set()
    for path in [*ROOT.glob("scripts/*.py"), *ROOT.glob("src/**/*.py"), *ROOT.glob("test/**/*.py"),
                 *ROOT.glob("bench/*.py")]:
        local = {p.stem for p in path.parent.glob("*.py")}  # a test's helper modules
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 else []
            for name in names:
                top = name.split(".")[0]
                if top not in sys.stdlib_module_names and top not in local:
                    uses.add((key_of(top, PYTHON_MODULES), path))
    return uses


def cmake_uses():
    text = "\n".join(p.read_text() for p in [ROOT / "CMakeLists.txt", *ROOT.glob("cmake/*.cmake")])
    uses = {(key_of(name, CMAKE_PACKAGES), "find_package") for name in re.findall(r"find_package\(([\w-]+)", text)}
    for block in re.findall(r"set\(CATKIN_DEPS(.*?)\)", text, re.S) + re.findall(r"CATKIN_DEPENDS(.*?)\n\s*DEPENDS", text, re.S):
        uses |= {(key_of(name, {}), "CMakeLists.txt catkin packages") for name in block.split()}
    return uses


def launch_uses():
    uses = {("roslaunch", "launch/")} if list(ROOT.glob("launch/*.launch")) else set()
    for path in [*ROOT.glob("launch/**/*.launch"), *ROOT.glob("test/**/*.test")]:
        uses |= {(key_of(name, {}), path) for name in re.findall(r'pkg="([^"]+)"', path.read_text())}
    return uses


def test_every_declared_dependency_is_used_and_every_use_declared():
    tree = ET.parse(ROOT / "package.xml")
    declared = {e.text.strip() for e in tree.getroot() if e.tag.endswith("depend") and e.text}
    uses = cpp_uses() | python_uses() | cmake_uses() | launch_uses()
    used = {key for key, _ in uses if key}
    assert not declared - used, f"declared in package.xml but used nowhere: {sorted(declared - used)}"
    where = {key: sorted(str(w) for k, w in uses if k == key)[:3] for key in used - declared}
    assert not where, f"used but not declared in package.xml: {where}"


def test_no_dependency_is_declared_twice():
    tree = ET.parse(ROOT / "package.xml")
    keys = [e.text.strip() for e in tree.getroot() if e.tag.endswith("depend") and e.text]
    assert len(keys) == len(set(keys)), sorted(k for k in keys if keys.count(k) > 1)

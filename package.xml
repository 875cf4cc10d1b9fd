<?xml version="1.0"?>
<package format="3">
  <name>edenet_localization</name>
  <version>0.1.0</version>
  <description>
    Vehicle localization from ground-penetrating radar (GPR): EDENet place recognition
    over a rolling window of GPR sweeps, matched against a prior descriptor map with UTM
    poses. Nodelet and node, map builder, simulator, importers and evaluation tools.
  </description>
  <maintainer email="dev@edenet-localization.invalid">edenet_localization developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <!-- rosdep keys of rosdistro's base.yaml / python.yaml (test/python/test_package_deps.py
       holds each one used and each use declared). -->
  <depend>roscpp</depend>
  <depend>roslib</depend>  <!-- ros/package.h: the package's folder at run time -->
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>rosbag</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>std_srvs</depend>  <!-- ~reset, ~global_localization -->
  <depend>topic_tools</depend>  <!-- ShapeShifter: the trace adapter reads any driver's type -->
  <depend>eigen</depend>
  <depend>boost</depend>  <!-- program_options: the tools' command lines -->
  <depend>libflann-dev</depend>
  <depend>libgeographic-dev</depend>
  <depend>libhdf5-dev</depend>
  <depend>libssl-dev</depend>  <!-- libcrypto: SHA-256 of maps, bags, weights -->
  <depend>yaml-cpp</depend>  <!-- the offline tools' config files -->
  <build_depend>nlohmann-json-dev</build_depend>  <!-- header-only: the weights-file header -->

  <!-- The Python package and tools, and the launch files. PyTorch (training, the parity
       tests) has no rosdep key: install it from the distribution (Debian: python3-torch,
       which scripts/install_deps.sh does) or with pip. -->
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <depend>tf2_msgs</depend>  <!-- static tf read from bags; the localization monitor reads /tf -->
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-h5py</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>

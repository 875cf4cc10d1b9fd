<!-- GPR localizer: as a nodelet (default, in its own or an existing manager) or standalone.
     roslaunch edenet_localization localizer.launch map:=MAP.h5 [weights:=W.edenet]
               [overlay:=config/localizer_cmu.yaml [overlay2:=...]] [standalone:=true] [manager:=name start_manager:=false] [scan_topic:=...] [odom_topic:=...]
               [rviz:=true]
-->
<launch>
  <arg name="standalone" default="false"/>
  <arg name="manager" default="gpr_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="name" default="localizer"/>
  <arg name="map"/>  <!-- map file from build_map (required) -->
  <arg name="weights" default=""/>  <!-- empty: the config's weights key (the shipped weights) -->
  <arg name="config" default="$(find edenet_localization)/config/localizer.yaml"/>
  <!-- a partial yaml whose keys override config: the cmu weights need
       overlay:=$(find edenet_localization)/config/localizer_cmu.yaml -->
  <arg name="overlay" default=""/>
  <!-- a second partial yaml over overlay: the fused descriptor on real ground is
       overlay:=.../localizer_real.yaml overlay2:=.../localizer_real_fused.yaml -->
  <arg name="overlay2" default=""/>
  <arg name="scan_topic" default="gpr/scan"/>
  <arg name="odom_topic" default="odom"/>  <!-- distance resampling, motion, map -> odom tf -->
  <arg name="fix_topic" default="gps/fix"/>  <!-- used with gps_prior: true -->
  <arg name="bond" default="true"/>  <!-- false: load with no bond (tests; avoids a teardown race) -->
  <arg name="rviz" default="false"/>  <!-- true: rviz with tf, pose, particle cloud, map entries (apt-get install rviz) -->
  <arg name="rviz_config" default="$(find edenet_localization)/config/localizer.rviz"/>

  <group if="$(arg standalone)">
    <include file="$(find edenet_localization)/launch/include/localizer_node.launch.xml">
      <arg name="name" value="$(arg name)"/>
      <arg name="map" value="$(arg map)"/>
      <arg name="weights" value="$(arg weights)"/>
      <arg name="config" value="$(arg config)"/>
      <arg name="overlay" value="$(arg overlay)"/>
      <arg name="overlay2" value="$(arg overlay2)"/>
      <arg name="scan_topic" value="$(arg scan_topic)"/>
      <arg name="odom_topic" value="$(arg odom_topic)"/>
      <arg name="fix_topic" value="$(arg fix_topic)"/>
    </include>
  </group>
  <group unless="$(arg standalone)">
    <include if="$(arg start_manager)" file="$(find edenet_localization)/launch/include/manager.launch.xml">
      <arg name="manager" value="$(arg manager)"/>
    </include>
    <include file="$(find edenet_localization)/launch/include/localizer_nodelet.launch.xml">
      <arg name="manager" value="$(arg manager)"/>
      <arg name="name" value="$(arg name)"/>
      <arg name="map" value="$(arg map)"/>
      <arg name="weights" value="$(arg weights)"/>
      <arg name="config" value="$(arg config)"/>
      <arg name="overlay" value="$(arg overlay)"/>
      <arg name="overlay2" value="$(arg overlay2)"/>
      <arg name="scan_topic" value="$(arg scan_topic)"/>
      <arg name="odom_topic" value="$(arg odom_topic)"/>
      <arg name="fix_topic" value="$(arg fix_topic)"/>
      <arg name="bond" value="$(arg bond)"/>
    </include>
  </group>
  <include if="$(arg rviz)" file="$(find edenet_localization)/launch/include/rviz.launch.xml">
    <arg name="name" value="$(arg name)"/>
    <arg name="config" value="$(arg rviz_config)"/>
  </include>
</launch>

<!-- The localizer loaded as a nodelet into an existing manager. -->
<launch>
  <arg name="manager"/>
  <arg name="name" default="localizer"/>
  <arg name="map"/>
  <arg name="weights" default="$(find edenet_localization)/config/weights/edenet_grounded_v1.edenet"/>
  <arg name="config" default="$(find edenet_localization)/config/localizer.yaml"/>
  <arg name="overlay" default=""/>  <!-- keys that override config (config/localizer_cmu.yaml) -->
  <arg name="scan_topic" default="gpr/scan"/>
  <arg name="odom_topic" default="odom"/>
  <arg name="fix_topic" default="gps/fix"/>  <!-- used with gps_prior: true -->
  <arg name="bond" default="true"/>  <!-- false: load with no bond (tests; avoids a teardown race) -->
  <arg     if="$(arg bond)" name="bond_flag" value=""/>
  <arg unless="$(arg bond)" name="bond_flag" value="--no-bond"/>
  <node pkg="nodelet" type="nodelet" name="$(arg name)" output="screen" required="true"
        args="load edenet_localization/LocalizerNodelet $(arg manager) $(arg bond_flag)">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(eval overlay != '')" command="load" file="$(arg overlay)"/>
    <param name="map" value="$(arg map)"/>
    <param name="weights" value="$(arg weights)"/>
    <remap from="gpr/scan" to="$(arg scan_topic)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
    <remap from="gps/fix" to="$(arg fix_topic)"/>
  </node>
</launch>

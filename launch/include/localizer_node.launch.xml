<!-- The localizer as a standalone process. -->
<launch>
  <arg name="name" default="localizer"/>
  <arg name="config" default="$(find edenet_localization)/config/localizer.yaml"/>
  <arg name="scan_topic" default="gpr/scan"/>
  <arg name="odom_topic" default="odom"/>
  <node pkg="edenet_localization" type="localizer_node" name="$(arg name)" output="screen" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <remap from="gpr/scan" to="$(arg scan_topic)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
  </node>
</launch>

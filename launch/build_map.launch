<!-- Builds a map file from mapping-run bags (no master needed by the tool itself; this
     wrapper is for launch-file workflows):
     roslaunch edenet_localization build_map.launch bags:="run1.bag run2.bag" out:=map.h5
     Poses from GPS instead of the pose topic: pose_topic:="" (utm_zone may then stay empty).
     Extend an existing map: extra:="-(-)extend old.h5". See docs/map_builder.md. -->
<launch>
  <arg name="bags" default=""/>       <!-- space-separated bag paths -->
  <arg name="out" default=""/>        <!-- map file to write (atomically) -->
  <arg name="weights" default=""/>   <!-- empty: the config's weights key (the shipped weights) -->
  <arg name="config" default="$(find edenet_localization)/config/localizer.yaml"/>
  <arg name="stride" default="0.5"/>  <!-- m of travel between map entries -->
  <arg name="utm_zone" default=""/>   <!-- e.g. 19N; needed when poses come from the pose topic -->
  <arg name="scan_topic" default="/gpr/scan"/>
  <arg name="fix_topic" default="/gps/fix"/>
  <arg name="odom_topic" default="/odom"/>
  <arg name="pose_topic" default="/ground_truth/pose"/>
  <arg name="extra" default=""/>      <!-- more build_map flags: -(-)set k=v, -(-)index-type, ... -->
  <node pkg="edenet_localization" type="build_map" name="build_map" output="screen" required="true"
        args="--bags '$(arg bags)' --out '$(arg out)' --weights '$(arg weights)' --config '$(arg config)'
              --stride $(arg stride) --utm-zone '$(arg utm_zone)' --scan-topic '$(arg scan_topic)'
              --fix-topic '$(arg fix_topic)' --odom-topic '$(arg odom_topic)' --pose-topic '$(arg pose_topic)'
              $(arg extra)"/>
</launch>

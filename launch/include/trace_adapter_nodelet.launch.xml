<!-- The trace adapter loaded as a nodelet into an existing manager (arguments and their
     defaults: gpr_driver_bridge.launch; docs/trace_adapter.md). -->
<launch>
  <arg name="manager"/>
  <arg name="name"/>
  <arg name="traces_topic"/>
  <arg name="scan_topic"/>
  <arg name="sample_interval_ns"/>
  <arg name="channels"/>
  <arg name="samples"/>
  <arg name="channel_spacing_m"/>
  <arg name="scale"/>
  <arg name="frame_id"/>
  <arg name="base_frame"/>
  <arg name="mount_x"/>
  <arg name="mount_y"/>
  <arg name="mount_yaw"/>
  <arg name="bond"/>
  <arg     if="$(arg bond)" name="bond_flag" value=""/>
  <arg unless="$(arg bond)" name="bond_flag" value="--no-bond"/>
  <node pkg="nodelet" type="nodelet" name="$(arg name)" output="screen" required="true" clear_params="true"
        args="load edenet_localization/TraceAdapterNodelet $(arg manager) $(arg bond_flag)">
    <param name="sample_interval_ns" type="double" value="$(arg sample_interval_ns)"/>
    <param name="channels" type="int" value="$(arg channels)"/>
    <param name="samples" type="int" value="$(arg samples)"/>
    <param name="channel_spacing_m" type="double" value="$(arg channel_spacing_m)"/>
    <param name="scale" type="double" value="$(arg scale)"/>
    <param name="frame_id" type="str" value="$(arg frame_id)"/>
    <param name="base_frame" type="str" value="$(arg base_frame)"/>
    <param name="mount_x" type="double" value="$(arg mount_x)"/>
    <param name="mount_y" type="double" value="$(arg mount_y)"/>
    <param name="mount_yaw" type="double" value="$(arg mount_yaw)"/>
    <remap from="traces" to="$(arg traces_topic)"/>
    <remap from="gpr/scan" to="$(arg scan_topic)"/>
  </node>
</launch>

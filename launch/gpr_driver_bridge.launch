<!-- A GPR driver's traces into the localizer: the trace adapter and the localizer as
     nodelets in one manager (the sweeps pass between them without a copy).
     roslaunch edenet_localization gpr_driver_bridge.launch map:=MAP.h5 sample_interval_ns:=NS
               [traces_topic:=gpr/traces] [channels:=C channel_spacing_m:=M] [samples:=D]
               [scale:=S] [frame_id:=gpr_array] [weights:=W.edenet] [overlay:=... [overlay2:=...]]
               [base_frame:=base_link mount_x:=X mount_y:=Y mount_yaw:=YAW]
               [manager:=name start_manager:=false] [odom_topic:=...]
     (docs/trace_adapter.md: the input types and what each parameter means.)
-->
<launch>
  <arg name="manager" default="gpr_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="name" default="localizer"/>
  <arg name="adapter_name" default="trace_adapter"/>
  <arg name="map"/>  <!-- map file from build_map (required) -->
  <arg name="weights" default=""/>  <!-- empty: the config's weights key (the shipped weights) -->
  <arg name="config" default="$(find edenet_localization)/config/localizer.yaml"/>
  <arg name="overlay" default=""/>  <!-- a partial yaml whose keys override config -->
  <arg name="overlay2" default=""/>  <!-- a second one over overlay -->
  <arg name="traces_topic" default="gpr/traces"/>  <!-- the driver's topic (the Noggin driver's default) -->
  <arg name="scan_topic" default="gpr/scan"/>  <!-- adapter out, localizer in -->
  <arg name="odom_topic" default="odom"/>
  <arg name="fix_topic" default="gps/fix"/>
  <!-- The driver's trace geometry. sample_interval_ns has no default: a wrong one would
       silently scale every depth (e.g. 0.1 for the Noggin driver's 100 ps). -->
  <arg name="sample_interval_ns"/>
  <arg name="channels" default="1"/>
  <arg name="samples" default="0"/>  <!-- > 0: drop traces of any other length -->
  <arg name="channel_spacing_m" default="0.0"/>  <!-- > 0 when channels > 1 -->
  <arg name="scale" default="1.0"/>  <!-- multiplies the samples (e.g. int16 counts to mV) -->
  <arg name="frame_id" default="gpr_array"/>  <!-- header-less inputs, or an empty header.frame_id -->
  <!-- The array's place on the vehicle, published on /tf_static when base_frame is set
       (leave it empty when the vehicle's URDF already gives base_link -> frame_id). -->
  <arg name="base_frame" default=""/>
  <arg name="mount_x" default="0.0"/>
  <arg name="mount_y" default="0.0"/>
  <arg name="mount_yaw" default="0.0"/>
  <arg name="bond" default="true"/>  <!-- false: load with no bond (tests; avoids a teardown race) -->

  <include if="$(arg start_manager)" file="$(find edenet_localization)/launch/include/manager.launch.xml">
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <include file="$(find edenet_localization)/launch/include/trace_adapter_nodelet.launch.xml">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="name" value="$(arg adapter_name)"/>
    <arg name="traces_topic" value="$(arg traces_topic)"/>
    <arg name="scan_topic" value="$(arg scan_topic)"/>
    <arg name="sample_interval_ns" value="$(arg sample_interval_ns)"/>
    <arg name="channels" value="$(arg channels)"/>
    <arg name="samples" value="$(arg samples)"/>
    <arg name="channel_spacing_m" value="$(arg channel_spacing_m)"/>
    <arg name="scale" value="$(arg scale)"/>
    <arg name="frame_id" value="$(arg frame_id)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
    <arg name="mount_x" value="$(arg mount_x)"/>
    <arg name="mount_y" value="$(arg mount_y)"/>
    <arg name="mount_yaw" value="$(arg mount_yaw)"/>
    <arg name="bond" value="$(arg bond)"/>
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
</launch>

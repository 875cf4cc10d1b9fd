<!-- The localizer loaded as a nodelet into an existing manager (arguments and their
     defaults: localizer.launch). -->
<launch>
  <arg name="manager"/>
  <arg name="name"/>
  <arg name="map"/>
  <arg name="weights"/>
  <arg name="config"/>
  <arg name="overlay"/>
  <arg name="overlay2"/>
  <arg name="scan_topic"/>
  <arg name="odom_topic"/>
  <arg name="fix_topic"/>
  <arg name="bond"/>
  <arg     if="$(arg bond)" name="bond_flag" value=""/>
  <arg unless="$(arg bond)" name="bond_flag" value="--no-bond"/>
  <node pkg="nodelet" type="nodelet" name="$(arg name)" output="screen" required="true" clear_params="true"
        args="load edenet_localization/LocalizerNodelet $(arg manager) $(arg bond_flag)">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(eval overlay != '')" command="load" file="$(arg overlay)"/>
    <rosparam if="$(eval overlay2 != '')" command="load" file="$(arg overlay2)"/>
    <param name="map" value="$(arg map)"/>
    <param if="$(eval weights != '')" name="weights" value="$(arg weights)"/>
    <remap from="gpr/scan" to="$(arg scan_topic)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
    <remap from="gps/fix" to="$(arg fix_topic)"/>
  </node>
</launch>

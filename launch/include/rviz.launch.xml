<!-- rviz with the localizer's display (arguments and their defaults: localizer.launch). The
     config names the localizer's topics relative to this namespace, for a node called
     "localizer": the remaps follow another name. -->
<launch>
  <arg name="name"/>
  <arg name="config"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(arg config)">
    <remap from="localizer/particlecloud" to="$(arg name)/particlecloud"/>
    <remap from="localizer/map_entries" to="$(arg name)/map_entries"/>
  </node>
</launch>

<!-- A nodelet manager for the GPR pipeline. -->
<launch>
  <arg name="manager" default="gpr_manager"/>
  <arg name="num_worker_threads" default="2"/>
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen">
    <param name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </node>
</launch>

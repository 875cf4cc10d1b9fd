<!-- A nodelet manager for the GPR pipeline. -->
<launch>
  <arg name="manager" default="gpr_manager"/>
  <arg name="num_worker_threads" default="2"/>
  <!-- $EDENET_LAUNCH_PREFIX (unset: none) runs the manager under a tool: gdb, valgrind,
       or the sanitizer runtimes (make sanitize). -->
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"
        launch-prefix="$(optenv EDENET_LAUNCH_PREFIX)">
    <param name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </node>
</launch>

<!-- The GPR simulator publishing live at the real rate (/gpr/scan, /gps/fix, /odom,
     /ground_truth/pose), e.g. to drive the localizer without a bag:
     roslaunch edenet_localization simulator.launch condition:=rainy
     (bags: rosrun edenet_localization gpr_simulate -(-)out run.bag ...; see docs/simulator.md) -->
<launch>
  <arg name="world_seed" default="9001"/>
  <arg name="run_seed" default="1"/>
  <arg name="sensor" default="grounded"/>
  <arg name="condition" default="sunny"/>
  <arg name="length" default="300"/>
  <node pkg="edenet_localization" type="gpr_simulate" name="gpr_simulate" output="screen" required="true"
        args="--live --world-seed $(arg world_seed) --run-seed $(arg run_seed) --sensor $(arg sensor) --condition $(arg condition) --length $(arg length)"/>
</launch>

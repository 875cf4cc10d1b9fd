<library path="lib/libedenet_localization_nodelet">
  <class name="edenet_localization/LocalizerNodelet"
         type="edenet::node::LocalizerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      GPR localizer: validates and preprocesses GprScan sweeps into a rolling window,
      computes its EDENet descriptor, searches the prior map and runs the place filter;
      publishes Localization, the pose, a NavSatFix, tf and /diagnostics (docs/localizer.md).
    </description>
  </class>
  <class name="edenet_localization/TraceAdapterNodelet"
         type="edenet::node::TraceAdapterNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Bridge from GPR drivers: turns Float32MultiArray, Int16MultiArray or Header + float32[]
      trace messages (e.g. GPRTrace) into GprScan; drops malformed input, counted on
      /diagnostics (docs/trace_adapter.md).
    </description>
  </class>
</library>

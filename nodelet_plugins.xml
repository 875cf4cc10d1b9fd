<library path="lib/libedenet_localization_nodelet">
  <class name="edenet_localization/LocalizerNodelet"
         type="edenet::node::LocalizerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      GPR localizer: validates and preprocesses GprScan sweeps into the rolling window
      (EDENet retrieval and the pose filter follow in later releases; see README).
    </description>
  </class>
</library>

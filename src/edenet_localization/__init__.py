"""edenet_localization's Python side: the EDENet reference model and its training
(edenet_localization.edenet), the replay evaluation (edenet_localization.evaluation), the
online metrics of a localizer replay (online_metrics) and the ROS monitor that collects
them (monitor); defaults come from config/localizer.yaml (defaults). The generated
messages live beside them in edenet_localization.msg."""

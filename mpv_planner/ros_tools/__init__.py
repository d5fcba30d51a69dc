"""Tools around the ``mpv_planner`` node: the ROS demo, the soak test and its client, MCAP recording.

The node (:mod:`mpv_planner.ros`) imports from here only the recorder, and only when
``record.path`` is set. Only this package and :mod:`mpv_planner.ros` import rclpy.
"""

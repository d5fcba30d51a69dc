"""The ROS 2 node (:mod:`.node`) and the in-process fault-injection demo (:mod:`.demo`).

The only subpackage that imports rclpy; message conversion lives in :mod:`mpv_msgs_py`."""

<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>mpv_planner</name>
  <version>0.1.0</version>
  <description>Fault-tolerant motion planning for manipulators by Minimal Path Violation (MPV): a ranked roadmap of diverse paths, re-validated on every C-space change.</description>
  <maintainer email="mpv_planner@example.invalid">mpv_planner developers</maintainer>
  <license>BSD-3-Clause</license>

  <!-- ROS interfaces the node (mpv_planner/ros) and mpv_msgs_py import -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>

  <!-- Python dependencies of the core (setup.py install_requires), by rosdep key -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numba</exec_depend>
  <exec_depend>python-fcl-pip</exec_depend>
  <exec_depend>python3-yourdfpy-pip</exec_depend>
  <exec_depend>python3-trimesh-pip</exec_depend>
  <exec_depend>python3-collada</exec_depend>
  <!-- MCAP recordings (mpv demo --record, the node's record.path) -->
  <exec_depend>mcap-ros2-support</exec_depend>
  <!-- ompl: the Python bindings come from the `ompl` wheel on PyPI (the rosdep key `ompl`
       is the C++ library only); threadpoolctl has no rosdep key: `pip install ompl threadpoolctl`. -->

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
  <!-- No rosdep keys: dask[distributed] for `mpv bench` on a cluster (setup.py extra `bench`),
       and the example-robot-data wheel the real-robot tests load (extra `robots`):
       pip install "dask[distributed]" example-robot-data -->

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

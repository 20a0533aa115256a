<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rover_bringup</name>
  <version>0.1.0</version>
  <description>Launcher, headless runner, recording (with rover_bag), figures, parameters and scenarios of the rough-terrain rover.</description>
  <maintainer email="rover-team@example.com">Rover team</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rover_bag</exec_depend>
  <exec_depend>rover_common</exec_depend>
  <exec_depend>rover_sim</exec_depend>
  <exec_depend>rover_observer</exec_depend>
  <exec_depend>rover_guidance</exec_depend>
  <exec_depend>rover_slam</exec_depend>
  <exec_depend>rover_control</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

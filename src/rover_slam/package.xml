<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rover_slam</name>
  <version>0.1.0</version>
  <description>EKF-SLAM (eqs. 37-43) with unknown data association: a sparse O(n^2) EKF in numpy (tested against filterpy).</description>
  <maintainer email="rover-team@example.com">Rover team</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rover_common</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-scipy</test_depend>
  <test_depend>python3-filterpy</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

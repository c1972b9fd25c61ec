<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>foon</name>
  <version>0.1.0</version>
  <description>libfoon: planning and execution of FOON recipes for robots (macro PDDL with Fast Downward, micro skill plans, DMP execution).</description>
  <maintainer email="libfoon@example.org">libfoon team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>eigen</depend>
  <build_depend>bullet</build_depend>
  <build_depend>urdfdom</build_depend>
  <build_depend>yaml-cpp</build_depend>
  <build_depend>cli11</build_depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>ompl</build_depend>
  <exec_depend>python3</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>graphviz</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>

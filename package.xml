<?xml version="1.0"?>
<package format="3">
  <name>formation_strategy</name>
  <version>0.1.0</version>
  <description>RoboCup Soccer Simulation 2D team with learned formation strategy (nets trained by
    Levenberg-Marquardt, modular scheme, context based reasoning, Hungarian position assignment).</description>
  <maintainer email="dev@formation-strategy.invalid">formation-strategy developers</maintainer>
  <license>MIT</license>
  <buildtool_depend>cmake</buildtool_depend>
  <build_depend>eigen</build_depend>
  <build_depend>boost</build_depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>spdlog</build_depend>
  <test_depend>gtest</test_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>

<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>tipover-studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>Apache-2.0</project_license>
  <name>Tipover Studio</name>
  <summary>Live tip-over stability of wheeled mobile manipulators</summary>
  <description>
    <p>
      Tipover Studio tells an engineer, live, how close a wheeled mobile manipulator is to
      tipping over, and what to change to stay upright. From a robot model (URDF and a small
      profile) and the state of one instant it computes the tip-over moment about every edge
      of the support polygon (the improved tip-over moment stability criterion of Ding, Liu,
      Hou and Ma), together with the ZMP, the force-angle margin, the moment-height measure,
      the wheels' normal forces and the traction.
    </p>
    <p>
      The window draws the robot, the tilted ground, the support polygon coloured by margin,
      the COM and the ZMP; panels hold joint sliders, platform motion and environment, the
      tip-over moments and their history, the avoidance suggestion and the criteria side by
      side. Scenarios, including the paper's cases, play on a timeline. The command-line
      program tipover runs the same core for scripts and batch work.
    </p>
  </description>
  <launchable type="desktop-id">tipover-studio.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
    <category>Robotics</category>
  </categories>
  <keywords>
    <keyword>robot</keyword>
    <keyword>tip-over</keyword>
    <keyword>stability</keyword>
    <keyword>URDF</keyword>
    <keyword>ZMP</keyword>
  </keywords>
  <provides>
    <binary>tipover-studio</binary>
    <binary>tipover</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-16"/>
  </releases>
</component>

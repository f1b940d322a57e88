<?xml version="1.0"?>
<!-- Mesh URIs of every kind: package:// found beside the URDF (pkg_a is an ancestor folder),
     a relative path, package:// found only through a search root (pkg_b lives in
     ../../other_root), and a package nobody has (pkg_c), used twice. -->
<robot name="meshes">
  <link name="base_link">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <visual>
      <geometry><mesh filename="package://pkg_a/meshes/part.stl"/></geometry>
    </visual>
    <visual>
      <geometry><mesh filename="../meshes/part.stl"/></geometry>
    </visual>
    <visual>
      <geometry><mesh filename="package://pkg_b/meshes/other.stl"/></geometry>
    </visual>
    <visual>
      <geometry><mesh filename="package://pkg_c/meshes/gone.stl"/></geometry>
    </visual>
  </link>
  <link name="link1">
    <visual>
      <geometry><mesh filename="package://pkg_c/meshes/gone.stl"/></geometry>
    </visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>

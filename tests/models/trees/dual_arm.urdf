<?xml version="1.0"?>
<!-- A service robot written for the tests: a differential base (massless base_footprint root, chassis on base_link, two driven wheels, front and rear swivel casters) carrying a lifting (prismatic) torso with two 7-DoF arms and a pan-tilt head; each gripper has a finger (a state joint), a second finger mirroring it and two finger tips on <mimic> joints (a tip mimics the second finger: a mimic of a mimic). 19 state joints, 6 mimic joints, 31 joints in all. -->
<robot name="dual_arm">
  <link name="base_footprint">
  </link>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="45.0"/>
      <inertia ixx="1.6" ixy="0" ixz="0" iyy="2.2" iyz="0" izz="3.0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.3" length="0.25"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.3" length="0.25"/></geometry>
    </collision>
  </link>
  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
  </joint>
  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.09" length="0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.09" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.26 -0.09" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="right_wheel">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.09" length="0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.09" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.26 -0.09" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="front_caster_fork">
    <inertial>
      <origin xyz="0 0 -0.03"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="-0.015 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.04 0.03 0.06"/></geometry>
    </visual>
  </link>
  <joint name="front_caster_swivel" type="continuous">
    <parent link="base_link"/>
    <child link="front_caster_fork"/>
    <origin xyz="0.24 0 -0.09" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="front_caster_wheel">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="front_caster_wheel_joint" type="continuous">
    <parent link="front_caster_fork"/>
    <child link="front_caster_wheel"/>
    <origin xyz="-0.03 0 -0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rear_caster_fork">
    <inertial>
      <origin xyz="0 0 -0.03"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="-0.015 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.04 0.03 0.06"/></geometry>
    </visual>
  </link>
  <joint name="rear_caster_swivel" type="continuous">
    <parent link="base_link"/>
    <child link="rear_caster_fork"/>
    <origin xyz="-0.24 0 -0.09" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="rear_caster_wheel">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="rear_caster_wheel_joint" type="continuous">
    <parent link="rear_caster_fork"/>
    <child link="rear_caster_wheel"/>
    <origin xyz="-0.03 0 -0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="torso_lift_link">
    <inertial>
      <origin xyz="-0.02 0 0.25"/>
      <mass value="12.0"/>
      <inertia ixx="0.45" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.12"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.5"/></geometry>
    </visual>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.125" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.4" velocity="0.1" effort="800"/>
  </joint>
  <link name="head_pan_link">
    <inertial>
      <origin xyz="0 0 0.03"/>
      <mass value="0.8"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.06"/></geometry>
    </visual>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_pan_link"/>
    <origin xyz="0 0 0.55" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" velocity="2.0" effort="10"/>
  </joint>
  <link name="head_tilt_link">
    <inertial>
      <origin xyz="0.04 0 0.02"/>
      <mass value="1.2"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/>
    </inertial>
    <visual>
      <origin xyz="0.04 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.1 0.2 0.08"/></geometry>
    </visual>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="1.2" velocity="2.0" effort="10"/>
  </joint>
  <link name="head_camera_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="head_camera_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="head_camera_link"/>
    <origin xyz="0.09 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="left_shoulder_pan_link">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.016" ixy="0" ixz="0" iyy="0.024" iyz="0" izz="0.024"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </visual>
  </link>
  <joint name="left_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="left_shoulder_pan_link"/>
    <origin xyz="0.05 0.2 0.4" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.3" upper="2.3" velocity="2.5" effort="60"/>
  </joint>
  <link name="left_shoulder_lift_link">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.014" ixy="0" ixz="0" iyy="0.020999999999999998" iyz="0" izz="0.020999999999999998"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </visual>
  </link>
  <joint name="left_shoulder_lift_joint" type="revolute">
    <parent link="left_shoulder_pan_link"/>
    <child link="left_shoulder_lift_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" velocity="2.5" effort="60"/>
  </joint>
  <link name="left_upperarm_roll_link">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.018000000000000002" iyz="0" izz="0.018000000000000002"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </visual>
  </link>
  <joint name="left_upperarm_roll_joint" type="revolute">
    <parent link="left_shoulder_lift_link"/>
    <child link="left_upperarm_roll_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1" upper="3.1" velocity="2.5" effort="30"/>
  </joint>
  <link name="left_elbow_flex_link">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.015000000000000001" iyz="0" izz="0.015000000000000001"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </visual>
  </link>
  <joint name="left_elbow_flex_joint" type="revolute">
    <parent link="left_upperarm_roll_link"/>
    <child link="left_elbow_flex_link"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="0.2" velocity="2.5" effort="30"/>
  </joint>
  <link name="left_forearm_roll_link">
    <inertial>
      <origin xyz="0.09 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
    <visual>
      <origin xyz="0.09 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
    </visual>
  </link>
  <joint name="left_forearm_roll_joint" type="revolute">
    <parent link="left_elbow_flex_link"/>
    <child link="left_forearm_roll_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1" upper="3.1" velocity="2.5" effort="15"/>
  </joint>
  <link name="left_wrist_flex_link">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.009000000000000001" iyz="0" izz="0.009000000000000001"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </visual>
  </link>
  <joint name="left_wrist_flex_joint" type="revolute">
    <parent link="left_forearm_roll_link"/>
    <child link="left_wrist_flex_link"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="2.5" effort="10"/>
  </joint>
  <link name="left_wrist_roll_link">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </visual>
  </link>
  <joint name="left_wrist_roll_joint" type="revolute">
    <parent link="left_wrist_flex_link"/>
    <child link="left_wrist_roll_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1" upper="3.1" velocity="2.5" effort="10"/>
  </joint>
  <link name="left_gripper_palm">
    <inertial>
      <origin xyz="0.04 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0.04 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.1 0.05"/></geometry>
    </visual>
  </link>
  <joint name="left_gripper_palm_joint" type="fixed">
    <parent link="left_wrist_roll_link"/>
    <child link="left_gripper_palm"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <link name="left_gripper_tool_frame">
  </link>
  <joint name="left_gripper_tool_joint" type="fixed">
    <parent link="left_gripper_palm"/>
    <child link="left_gripper_tool_frame"/>
    <origin xyz="0.14 0 0" rpy="0 0 0"/>
  </joint>
  <link name="left_gripper_l_finger_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.01 0.01 0.04"/></geometry>
    </visual>
  </link>
  <joint name="left_gripper_l_finger_joint" type="revolute">
    <parent link="left_gripper_palm"/>
    <child link="left_gripper_l_finger_link"/>
    <origin xyz="0.08 0.03 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="1.0" effort="5"/>
  </joint>
  <link name="left_gripper_l_finger_tip_link">
    <inertial>
      <origin xyz="0.015 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.01 0.01 0.03"/></geometry>
    </visual>
  </link>
  <joint name="left_gripper_l_finger_tip_joint" type="revolute">
    <parent link="left_gripper_l_finger_link"/>
    <child link="left_gripper_l_finger_tip_link"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="1.0" effort="5"/>
    <mimic joint="left_gripper_l_finger_joint" multiplier="-0.5" offset="0.02"/>
  </joint>
  <link name="left_gripper_r_finger_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.01 0.01 0.04"/></geometry>
    </visual>
  </link>
  <joint name="left_gripper_r_finger_joint" type="revolute">
    <parent link="left_gripper_palm"/>
    <child link="left_gripper_r_finger_link"/>
    <origin xyz="0.08 -0.03 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="1.0" effort="5"/>
    <mimic joint="left_gripper_l_finger_joint" multiplier="-1.0" offset="0.0"/>
  </joint>
  <link name="left_gripper_r_finger_tip_link">
    <inertial>
      <origin xyz="0.015 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.01 0.01 0.03"/></geometry>
    </visual>
  </link>
  <joint name="left_gripper_r_finger_tip_joint" type="revolute">
    <parent link="left_gripper_r_finger_link"/>
    <child link="left_gripper_r_finger_tip_link"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="1.0" effort="5"/>
    <mimic joint="left_gripper_r_finger_joint" multiplier="-0.5" offset="0.02"/>
  </joint>
  <link name="right_shoulder_pan_link">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.016" ixy="0" ixz="0" iyy="0.024" iyz="0" izz="0.024"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </visual>
  </link>
  <joint name="right_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="right_shoulder_pan_link"/>
    <origin xyz="0.05 -0.2 0.4" rpy="0 0 -0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.3" upper="2.3" velocity="2.5" effort="60"/>
  </joint>
  <link name="right_shoulder_lift_link">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.014" ixy="0" ixz="0" iyy="0.020999999999999998" iyz="0" izz="0.020999999999999998"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </visual>
  </link>
  <joint name="right_shoulder_lift_joint" type="revolute">
    <parent link="right_shoulder_pan_link"/>
    <child link="right_shoulder_lift_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" velocity="2.5" effort="60"/>
  </joint>
  <link name="right_upperarm_roll_link">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.018000000000000002" iyz="0" izz="0.018000000000000002"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </visual>
  </link>
  <joint name="right_upperarm_roll_joint" type="revolute">
    <parent link="right_shoulder_lift_link"/>
    <child link="right_upperarm_roll_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1" upper="3.1" velocity="2.5" effort="30"/>
  </joint>
  <link name="right_elbow_flex_link">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.015000000000000001" iyz="0" izz="0.015000000000000001"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </visual>
  </link>
  <joint name="right_elbow_flex_joint" type="revolute">
    <parent link="right_upperarm_roll_link"/>
    <child link="right_elbow_flex_link"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="0.2" velocity="2.5" effort="30"/>
  </joint>
  <link name="right_forearm_roll_link">
    <inertial>
      <origin xyz="0.09 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
    <visual>
      <origin xyz="0.09 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
    </visual>
  </link>
  <joint name="right_forearm_roll_joint" type="revolute">
    <parent link="right_elbow_flex_link"/>
    <child link="right_forearm_roll_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1" upper="3.1" velocity="2.5" effort="15"/>
  </joint>
  <link name="right_wrist_flex_link">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.009000000000000001" iyz="0" izz="0.009000000000000001"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </visual>
  </link>
  <joint name="right_wrist_flex_joint" type="revolute">
    <parent link="right_forearm_roll_link"/>
    <child link="right_wrist_flex_link"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="2.5" effort="10"/>
  </joint>
  <link name="right_wrist_roll_link">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </visual>
  </link>
  <joint name="right_wrist_roll_joint" type="revolute">
    <parent link="right_wrist_flex_link"/>
    <child link="right_wrist_roll_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1" upper="3.1" velocity="2.5" effort="10"/>
  </joint>
  <link name="right_gripper_palm">
    <inertial>
      <origin xyz="0.04 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0.04 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.1 0.05"/></geometry>
    </visual>
  </link>
  <joint name="right_gripper_palm_joint" type="fixed">
    <parent link="right_wrist_roll_link"/>
    <child link="right_gripper_palm"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <link name="right_gripper_tool_frame">
  </link>
  <joint name="right_gripper_tool_joint" type="fixed">
    <parent link="right_gripper_palm"/>
    <child link="right_gripper_tool_frame"/>
    <origin xyz="0.14 0 0" rpy="0 0 0"/>
  </joint>
  <link name="right_gripper_l_finger_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.01 0.01 0.04"/></geometry>
    </visual>
  </link>
  <joint name="right_gripper_l_finger_joint" type="revolute">
    <parent link="right_gripper_palm"/>
    <child link="right_gripper_l_finger_link"/>
    <origin xyz="0.08 0.03 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="1.0" effort="5"/>
  </joint>
  <link name="right_gripper_l_finger_tip_link">
    <inertial>
      <origin xyz="0.015 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.01 0.01 0.03"/></geometry>
    </visual>
  </link>
  <joint name="right_gripper_l_finger_tip_joint" type="revolute">
    <parent link="right_gripper_l_finger_link"/>
    <child link="right_gripper_l_finger_tip_link"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="1.0" effort="5"/>
    <mimic joint="right_gripper_l_finger_joint" multiplier="-0.5" offset="0.02"/>
  </joint>
  <link name="right_gripper_r_finger_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.01 0.01 0.04"/></geometry>
    </visual>
  </link>
  <joint name="right_gripper_r_finger_joint" type="revolute">
    <parent link="right_gripper_palm"/>
    <child link="right_gripper_r_finger_link"/>
    <origin xyz="0.08 -0.03 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="1.0" effort="5"/>
    <mimic joint="right_gripper_l_finger_joint" multiplier="-1.0" offset="0.0"/>
  </joint>
  <link name="right_gripper_r_finger_tip_link">
    <inertial>
      <origin xyz="0.015 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><box size="0.01 0.01 0.03"/></geometry>
    </visual>
  </link>
  <joint name="right_gripper_r_finger_tip_joint" type="revolute">
    <parent link="right_gripper_r_finger_link"/>
    <child link="right_gripper_r_finger_tip_link"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="1.0" effort="5"/>
    <mimic joint="right_gripper_r_finger_joint" multiplier="-0.5" offset="0.02"/>
  </joint>
</robot>

<?xml version="1.0"?>
<robot name="leo">
  <!-- Generated from the compiled MJCF by `python -m description.urdf`; do not edit. -->
  <material name="cream">
    <color rgba="0.89 0.77 0.61 1" />
  </material>
  <material name="dark_fur">
    <color rgba="0.3 0.19 0.1 1" />
  </material>
  <material name="ear_inner">
    <color rgba="0.86 0.62 0.55 1" />
  </material>
  <material name="fur">
    <color rgba="0.55 0.39 0.23 1" />
  </material>
  <material name="iris">
    <color rgba="0.42 0.24 0.09 1" />
  </material>
  <material name="lip">
    <color rgba="0.45 0.22 0.2 1" />
  </material>
  <material name="nose">
    <color rgba="0.12 0.08 0.07 1" />
  </material>
  <material name="pupil">
    <color rgba="0.03 0.02 0.02 1" />
  </material>
  <material name="sclera">
    <color rgba="0.96 0.94 0.9 1" />
  </material>
  <material name="skin">
    <color rgba="0.72 0.55 0.43 1" />
  </material>
  <link name="world" />
  <link name="base">
    <inertial>
      <origin xyz="0.0443103276185 0 -0.00966108002862" rpy="3.14159265359 -0.787458638537 0" />
      <mass value="1.45746205365" />
      <inertia ixx="0.0139571219358" ixy="0" ixz="0" iyy="0.0113344060146" iyz="0" izz="0.00606373565045" />
    </inertial>
    <visual name="pelvis">
      <origin xyz="0 0 0.03" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.085" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="thigh_l">
      <origin xyz="0.055 0.055 -0.005" rpy="0.785398163397 -1.44293286084 -0.698836682746" />
      <geometry>
        <cylinder radius="0.035" length="0.110905365064" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="thigh_l">
      <origin xyz="0.11 0.06 -0.01" rpy="0.785398163397 -1.44293286084 -0.698836682746" />
      <geometry>
        <sphere radius="0.035" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="thigh_l">
      <origin xyz="0 0.05 0" rpy="0.785398163397 -1.44293286084 -0.698836682746" />
      <geometry>
        <sphere radius="0.035" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="thigh_r">
      <origin xyz="0.055 -0.055 -0.005" rpy="-0.785398163397 -1.44293286084 0.698836682746" />
      <geometry>
        <cylinder radius="0.035" length="0.110905365064" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="thigh_r">
      <origin xyz="0.11 -0.06 -0.01" rpy="-0.785398163397 -1.44293286084 0.698836682746" />
      <geometry>
        <sphere radius="0.035" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="thigh_r">
      <origin xyz="0 -0.05 0" rpy="-0.785398163397 -1.44293286084 0.698836682746" />
      <geometry>
        <sphere radius="0.035" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="shin_l">
      <origin xyz="0.115 0.0625 -0.075" rpy="0.0384425900212 -0.0767153926137 -0.00147547424886" />
      <geometry>
        <cylinder radius="0.03" length="0.130479883507" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="shin_l">
      <origin xyz="0.12 0.065 -0.14" rpy="0.0384425900212 -0.0767153926137 -0.00147547424886" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="shin_l">
      <origin xyz="0.11 0.06 -0.01" rpy="0.0384425900212 -0.0767153926137 -0.00147547424886" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="shin_r">
      <origin xyz="0.115 -0.0625 -0.075" rpy="-0.0384425900212 -0.0767153926137 0.00147547424886" />
      <geometry>
        <cylinder radius="0.03" length="0.130479883507" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="shin_r">
      <origin xyz="0.12 -0.065 -0.14" rpy="-0.0384425900212 -0.0767153926137 0.00147547424886" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="shin_r">
      <origin xyz="0.11 -0.06 -0.01" rpy="-0.0384425900212 -0.0767153926137 0.00147547424886" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="foot_l">
      <origin xyz="0.15 0.065 -0.165" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0333333333333" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="foot_r">
      <origin xyz="0.15 -0.065 -0.165" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0333333333333" />
      </geometry>
      <material name="dark_fur" />
    </visual>
  </link>
  <joint name="world_to_base" type="fixed">
    <origin xyz="0 0 0.6" rpy="0 0 0" />
    <parent link="world" />
    <child link="base" />
  </joint>
  <link name="torso_yaw_link">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0" />
      <mass value="0.3" />
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006" />
    </inertial>
    <visual name="waist">
      <origin xyz="0 0 0.01" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.07" />
      </geometry>
      <material name="fur" />
    </visual>
  </link>
  <joint name="torso_yaw" type="revolute">
    <origin xyz="0 0 0.06" rpy="0 0 0" />
    <parent link="base" />
    <child link="torso_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.6" upper="0.6" effort="30" velocity="0.6" />
    <dynamics damping="2" friction="0.3" />
  </joint>
  <link name="torso_pitch_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0" />
      <mass value="0.3" />
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006" />
    </inertial>
    <visual name="lower_back">
      <origin xyz="-0.01 0 0.04" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.07" />
      </geometry>
      <material name="fur" />
    </visual>
  </link>
  <joint name="torso_pitch" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="torso_yaw_link" />
    <child link="torso_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.3" upper="0.5" effort="30" velocity="0.6" />
    <dynamics damping="2" friction="0.3" />
  </joint>
  <link name="torso_roll_link">
    <inertial>
      <origin xyz="0.00935875216638 0 0.115320623917" rpy="0 -0.0926837247951 0" />
      <mass value="1.81269896112" />
      <inertia ixx="0.00878888997632" ixy="0" ixz="0" iyy="0.008248812044" iyz="0" izz="0.00596851664775" />
    </inertial>
    <visual name="chest">
      <origin xyz="0 0 0.12" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.105" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="belly">
      <origin xyz="0.04 0 0.1" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0716666666667" />
      </geometry>
      <material name="cream" />
    </visual>
    <collision name="chest_collision">
      <origin xyz="0 0 0.12" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.08" length="0.14" />
      </geometry>
    </collision>
    <collision name="chest_collision">
      <origin xyz="0 0 0.05" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.08" />
      </geometry>
    </collision>
    <collision name="chest_collision">
      <origin xyz="0 0 0.19" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.08" />
      </geometry>
    </collision>
  </link>
  <joint name="torso_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="torso_pitch_link" />
    <child link="torso_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.3" upper="0.3" effort="30" velocity="0.6" />
    <dynamics damping="2" friction="0.3" />
  </joint>
  <link name="neck_yaw_link">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0" />
      <mass value="0.08" />
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="6e-05" iyz="0" izz="6e-05" />
    </inertial>
    <visual name="neck_ruff">
      <origin xyz="0 0 0.01" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0416666666667" />
      </geometry>
      <material name="fur" />
    </visual>
  </link>
  <joint name="neck_yaw" type="revolute">
    <origin xyz="0 0 0.235" rpy="0 0 0" />
    <parent link="torso_roll_link" />
    <child link="neck_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.2" upper="1.2" effort="8" velocity="2.5" />
    <dynamics damping="0.3" friction="0.08" />
  </joint>
  <link name="neck_pitch_link">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0" />
      <mass value="0.08" />
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="6e-05" iyz="0" izz="6e-05" />
    </inertial>
    <visual name="neck">
      <origin xyz="0 0 0.03" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.035" length="0.04" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="neck">
      <origin xyz="0 0 0.01" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.035" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="neck">
      <origin xyz="0 0 0.05" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.035" />
      </geometry>
      <material name="fur" />
    </visual>
  </link>
  <joint name="neck_pitch" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="neck_yaw_link" />
    <child link="neck_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.5" upper="0.6" effort="8" velocity="2.5" />
    <dynamics damping="0.3" friction="0.08" />
  </joint>
  <link name="neck_roll_link">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05" />
    </inertial>
    <visual name="neck_top">
      <origin xyz="0 0 0.01" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0303333333333" />
      </geometry>
      <material name="fur" />
    </visual>
  </link>
  <joint name="neck_roll" type="revolute">
    <origin xyz="0 0 0.05" rpy="0 0 0" />
    <parent link="neck_pitch_link" />
    <child link="neck_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.4" upper="0.4" effort="8" velocity="2.5" />
    <dynamics damping="0.3" friction="0.08" />
  </joint>
  <link name="head_pitch_link">
    <inertial>
      <origin xyz="0.0184067986552 0 0.0596142003309" rpy="3.14159265359 -1.05626384127 0" />
      <mass value="0.753539900616" />
      <inertia ixx="0.00217292139964" ixy="0" ixz="0" iyy="0.00192241117116" iyz="0" izz="0.00176246196086" />
    </inertial>
    <visual name="skull">
      <origin xyz="0.005 0 0.065" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0756666666667" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="cheek_l">
      <origin xyz="0.045 0.045 0.035" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0366666666667" />
      </geometry>
      <material name="cream" />
    </visual>
    <visual name="cheek_r">
      <origin xyz="0.045 -0.045 0.035" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0366666666667" />
      </geometry>
      <material name="cream" />
    </visual>
    <visual name="forehead_tuft">
      <origin xyz="0.04 0 0.125" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0293333333333" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="muzzle">
      <origin xyz="0.075 0 0.032" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0373333333333" />
      </geometry>
      <material name="cream" />
    </visual>
    <collision name="head_collision">
      <origin xyz="0.01 0 0.06" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.08" />
      </geometry>
    </collision>
  </link>
  <joint name="head_pitch" type="revolute">
    <origin xyz="0 0 0.02" rpy="0 0 0" />
    <parent link="neck_roll_link" />
    <child link="head_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.5" upper="0.5" effort="8" velocity="2.5" />
    <dynamics damping="0.3" friction="0.08" />
  </joint>
  <link name="head_gaze" />
  <joint name="head_pitch_link_to_head_gaze" type="fixed">
    <origin xyz="0.07 0 0.07" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="head_gaze" />
  </joint>
  <link name="eye_pan_l_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.004" />
      <inertia ixx="4e-07" ixy="0" ixz="0" iyy="4e-07" iyz="0" izz="4e-07" />
    </inertial>
  </link>
  <joint name="eye_pan_l" type="revolute">
    <origin xyz="0.07 0.033 0.07" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="eye_pan_l_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.7" upper="0.7" effort="0.3" velocity="8" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="eye_tilt_l_link">
    <inertial>
      <origin xyz="0.000955340510463 0 0" rpy="1.57079632679 0 1.57079632679" />
      <mass value="0.00779146394017" />
      <inertia ixx="1.07292058883e-06" ixy="0" ixz="0" iyy="1.07292058883e-06" iyz="0" izz="9.68601112885e-07" />
    </inertial>
    <visual name="sclera_l">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="sclera" />
    </visual>
    <visual name="iris_l">
      <origin xyz="0.0158 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.008" />
      </geometry>
      <material name="iris" />
    </visual>
    <visual name="pupil_l">
      <origin xyz="0.0186 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.00383333333333" />
      </geometry>
      <material name="pupil" />
    </visual>
  </link>
  <joint name="eye_tilt_l" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="eye_pan_l_link" />
    <child link="eye_tilt_l_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.6" upper="0.6" effort="0.3" velocity="8" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="gaze_l" />
  <joint name="eye_tilt_l_link_to_gaze_l" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="eye_tilt_l_link" />
    <child link="gaze_l" />
  </joint>
  <link name="eye_pan_r_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.004" />
      <inertia ixx="4e-07" ixy="0" ixz="0" iyy="4e-07" iyz="0" izz="4e-07" />
    </inertial>
  </link>
  <joint name="eye_pan_r" type="revolute">
    <origin xyz="0.07 -0.033 0.07" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="eye_pan_r_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.7" upper="0.7" effort="0.3" velocity="8" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="eye_tilt_r_link">
    <inertial>
      <origin xyz="0.000955340510463 0 0" rpy="1.57079632679 0 1.57079632679" />
      <mass value="0.00779146394017" />
      <inertia ixx="1.07292058883e-06" ixy="0" ixz="0" iyy="1.07292058883e-06" iyz="0" izz="9.68601112885e-07" />
    </inertial>
    <visual name="sclera_r">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="sclera" />
    </visual>
    <visual name="iris_r">
      <origin xyz="0.0158 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.008" />
      </geometry>
      <material name="iris" />
    </visual>
    <visual name="pupil_r">
      <origin xyz="0.0186 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.00383333333333" />
      </geometry>
      <material name="pupil" />
    </visual>
  </link>
  <joint name="eye_tilt_r" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="eye_pan_r_link" />
    <child link="eye_tilt_r_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.6" upper="0.6" effort="0.3" velocity="8" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="gaze_r" />
  <joint name="eye_tilt_r_link_to_gaze_r" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="eye_tilt_r_link" />
    <child link="gaze_r" />
  </joint>
  <link name="lid_upper_l_link">
    <inertial>
      <origin xyz="0.004 0 0.0175" rpy="0 0 0" />
      <mass value="0.00221670777637" />
      <inertia ixx="2.17237362085e-07" ixy="0" ixz="0" iyy="8.5564920168e-08" iyz="0" izz="2.59354809836e-07" />
    </inertial>
    <visual name="lid_upper_l">
      <origin xyz="0.004 0 0.0175" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0133333333333" />
      </geometry>
      <material name="fur" />
    </visual>
  </link>
  <joint name="lid_upper_l" type="revolute">
    <origin xyz="0.07 0.033 0.07" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="lid_upper_l_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.3" upper="1.1" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0.001" />
  </joint>
  <link name="lid_upper_edge_l" />
  <joint name="lid_upper_l_link_to_lid_upper_edge_l" type="fixed">
    <origin xyz="0.014 0 0.013" rpy="0 0 0" />
    <parent link="lid_upper_l_link" />
    <child link="lid_upper_edge_l" />
  </joint>
  <link name="lid_lower_l_link">
    <inertial>
      <origin xyz="0.004 0 -0.0175" rpy="0 0 0" />
      <mass value="0.0016587609211" />
      <inertia ixx="1.4464395232e-07" ixy="0" ixz="0" iyy="5.20850929224e-08" iyz="0" izz="1.72842887978e-07" />
    </inertial>
    <visual name="lid_lower_l">
      <origin xyz="0.004 0 -0.0175" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0123333333333" />
      </geometry>
      <material name="cream" />
    </visual>
  </link>
  <joint name="lid_lower_l" type="revolute">
    <origin xyz="0.07 0.033 0.07" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="lid_lower_l_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.3" upper="0.8" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0.001" />
  </joint>
  <link name="lid_lower_edge_l" />
  <joint name="lid_lower_l_link_to_lid_lower_edge_l" type="fixed">
    <origin xyz="0.013 0 -0.013" rpy="0 0 0" />
    <parent link="lid_lower_l_link" />
    <child link="lid_lower_edge_l" />
  </joint>
  <link name="lid_upper_r_link">
    <inertial>
      <origin xyz="0.004 0 0.0175" rpy="0 0 0" />
      <mass value="0.00221670777637" />
      <inertia ixx="2.17237362085e-07" ixy="0" ixz="0" iyy="8.5564920168e-08" iyz="0" izz="2.59354809836e-07" />
    </inertial>
    <visual name="lid_upper_r">
      <origin xyz="0.004 0 0.0175" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0133333333333" />
      </geometry>
      <material name="fur" />
    </visual>
  </link>
  <joint name="lid_upper_r" type="revolute">
    <origin xyz="0.07 -0.033 0.07" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="lid_upper_r_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.3" upper="1.1" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0.001" />
  </joint>
  <link name="lid_upper_edge_r" />
  <joint name="lid_upper_r_link_to_lid_upper_edge_r" type="fixed">
    <origin xyz="0.014 0 0.013" rpy="0 0 0" />
    <parent link="lid_upper_r_link" />
    <child link="lid_upper_edge_r" />
  </joint>
  <link name="lid_lower_r_link">
    <inertial>
      <origin xyz="0.004 0 -0.0175" rpy="0 0 0" />
      <mass value="0.0016587609211" />
      <inertia ixx="1.4464395232e-07" ixy="0" ixz="0" iyy="5.20850929224e-08" iyz="0" izz="1.72842887978e-07" />
    </inertial>
    <visual name="lid_lower_r">
      <origin xyz="0.004 0 -0.0175" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0123333333333" />
      </geometry>
      <material name="cream" />
    </visual>
  </link>
  <joint name="lid_lower_r" type="revolute">
    <origin xyz="0.07 -0.033 0.07" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="lid_lower_r_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.3" upper="0.8" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0.001" />
  </joint>
  <link name="lid_lower_edge_r" />
  <joint name="lid_lower_r_link_to_lid_lower_edge_r" type="fixed">
    <origin xyz="0.013 0 -0.013" rpy="0 0 0" />
    <parent link="lid_lower_r_link" />
    <child link="lid_lower_edge_r" />
  </joint>
  <link name="brow_inner_l_link">
    <inertial>
      <origin xyz="0 -0.011 0" rpy="-1.57079632679 0 0" />
      <mass value="0.000412176956151" />
      <inertia ixx="2.76078135849e-08" ixy="0" ixz="0" iyy="2.76078135849e-08" iyz="0" izz="3.16873601412e-09" />
    </inertial>
    <visual name="brow_inner_l">
      <origin xyz="0 -0.011 0" rpy="-1.57079632679 0 0" />
      <geometry>
        <cylinder radius="0.004" length="0.022" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_inner_l">
      <origin xyz="0 -0.022 0" rpy="-1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_inner_l">
      <origin xyz="0 0 0" rpy="-1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
  </link>
  <joint name="brow_inner_l" type="revolute">
    <origin xyz="0.082 0.033 0.097" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="brow_inner_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.5" upper="0.5" effort="0.1" velocity="5" />
    <dynamics damping="0.001" friction="0.001" />
  </joint>
  <link name="brow_inner_tip_l" />
  <joint name="brow_inner_l_link_to_brow_inner_tip_l" type="fixed">
    <origin xyz="0 -0.022 0" rpy="0 0 0" />
    <parent link="brow_inner_l_link" />
    <child link="brow_inner_tip_l" />
  </joint>
  <link name="brow_outer_l_link">
    <inertial>
      <origin xyz="-0.0025 0.011 0" rpy="1.57079632679 0.223476601141 0.223476601141" />
      <mass value="0.000420637064286" />
      <inertia ixx="2.92619896777e-08" ixy="0" ixz="0" iyy="2.92619896777e-08" iyz="0" izz="3.2364168792e-09" />
    </inertial>
    <visual name="brow_outer_l">
      <origin xyz="-0.0025 0.011 0" rpy="1.57079632679 0.223476601141 0.223476601141" />
      <geometry>
        <cylinder radius="0.004" length="0.0225610283454" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_outer_l">
      <origin xyz="-0.005 0.022 0" rpy="1.57079632679 0.223476601141 0.223476601141" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_outer_l">
      <origin xyz="0 0 0" rpy="1.57079632679 0.223476601141 0.223476601141" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
  </link>
  <joint name="brow_outer_l" type="revolute">
    <origin xyz="0.082 0.033 0.097" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="brow_outer_l_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.5" upper="0.5" effort="0.1" velocity="5" />
    <dynamics damping="0.001" friction="0.001" />
  </joint>
  <link name="brow_outer_tip_l" />
  <joint name="brow_outer_l_link_to_brow_outer_tip_l" type="fixed">
    <origin xyz="-0.005 0.022 0" rpy="0 0 0" />
    <parent link="brow_outer_l_link" />
    <child link="brow_outer_tip_l" />
  </joint>
  <link name="brow_inner_r_link">
    <inertial>
      <origin xyz="0 0.011 0" rpy="1.57079632679 0 0" />
      <mass value="0.000412176956151" />
      <inertia ixx="2.76078135849e-08" ixy="0" ixz="0" iyy="2.76078135849e-08" iyz="0" izz="3.16873601412e-09" />
    </inertial>
    <visual name="brow_inner_r">
      <origin xyz="0 0.011 0" rpy="1.57079632679 0 0" />
      <geometry>
        <cylinder radius="0.004" length="0.022" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_inner_r">
      <origin xyz="0 0.022 0" rpy="1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_inner_r">
      <origin xyz="0 0 0" rpy="1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
  </link>
  <joint name="brow_inner_r" type="revolute">
    <origin xyz="0.082 -0.033 0.097" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="brow_inner_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.5" upper="0.5" effort="0.1" velocity="5" />
    <dynamics damping="0.001" friction="0.001" />
  </joint>
  <link name="brow_inner_tip_r" />
  <joint name="brow_inner_r_link_to_brow_inner_tip_r" type="fixed">
    <origin xyz="0 0.022 0" rpy="0 0 0" />
    <parent link="brow_inner_r_link" />
    <child link="brow_inner_tip_r" />
  </joint>
  <link name="brow_outer_r_link">
    <inertial>
      <origin xyz="-0.0025 -0.011 0" rpy="-1.57079632679 0.223476601141 -0.223476601141" />
      <mass value="0.000420637064286" />
      <inertia ixx="2.92619896777e-08" ixy="0" ixz="0" iyy="2.92619896777e-08" iyz="0" izz="3.2364168792e-09" />
    </inertial>
    <visual name="brow_outer_r">
      <origin xyz="-0.0025 -0.011 0" rpy="-1.57079632679 0.223476601141 -0.223476601141" />
      <geometry>
        <cylinder radius="0.004" length="0.0225610283454" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_outer_r">
      <origin xyz="-0.005 -0.022 0" rpy="-1.57079632679 0.223476601141 -0.223476601141" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_outer_r">
      <origin xyz="0 0 0" rpy="-1.57079632679 0.223476601141 -0.223476601141" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
  </link>
  <joint name="brow_outer_r" type="revolute">
    <origin xyz="0.082 -0.033 0.097" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="brow_outer_r_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.5" upper="0.5" effort="0.1" velocity="5" />
    <dynamics damping="0.001" friction="0.001" />
  </joint>
  <link name="brow_outer_tip_r" />
  <joint name="brow_outer_r_link_to_brow_outer_tip_r" type="fixed">
    <origin xyz="-0.005 -0.022 0" rpy="0 0 0" />
    <parent link="brow_outer_r_link" />
    <child link="brow_outer_tip_r" />
  </joint>
  <link name="ear_yaw_l_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.01" />
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06" />
    </inertial>
  </link>
  <joint name="ear_yaw_l" type="revolute">
    <origin xyz="-0.01 0.065 0.115" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="ear_yaw_l_link" />
    <axis xyz="0 0 -1" />
    <limit lower="-0.6" upper="0.6" effort="1" velocity="5" />
    <dynamics damping="0.01" friction="0.01" />
  </joint>
  <link name="ear_pitch_l_link">
    <inertial>
      <origin xyz="0.00212232030265 0.095 -0.005" rpy="1.57079632679 0 0" />
      <mass value="0.0996513189719" />
      <inertia ixx="0.000217828609822" ixy="0" ixz="0" iyy="0.000194765642188" iyz="0" izz="3.53304433364e-05" />
    </inertial>
    <visual name="ear_l">
      <origin xyz="0 0.095 -0.005" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.052" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="ear_inner_l">
      <origin xyz="0.011 0.095 -0.005" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0403333333333" />
      </geometry>
      <material name="ear_inner" />
    </visual>
    <collision name="ear_l_collision">
      <origin xyz="0 0.0975 -0.005" rpy="1.57079632679 0 0" />
      <geometry>
        <cylinder radius="0.03" length="0.135" />
      </geometry>
    </collision>
    <collision name="ear_l_collision">
      <origin xyz="0 0.165 -0.005" rpy="1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
    <collision name="ear_l_collision">
      <origin xyz="0 0.03 -0.005" rpy="1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
  </link>
  <joint name="ear_pitch_l" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="ear_yaw_l_link" />
    <child link="ear_pitch_l_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.9" upper="0.8" effort="1" velocity="5" />
    <dynamics damping="0.01" friction="0.01" />
  </joint>
  <link name="ear_tip_l" />
  <joint name="ear_pitch_l_link_to_ear_tip_l" type="fixed">
    <origin xyz="0 0.19 -0.005" rpy="0 0 0" />
    <parent link="ear_pitch_l_link" />
    <child link="ear_tip_l" />
  </joint>
  <link name="ear_yaw_r_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.01" />
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06" />
    </inertial>
  </link>
  <joint name="ear_yaw_r" type="revolute">
    <origin xyz="-0.01 -0.065 0.115" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="ear_yaw_r_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.6" upper="0.6" effort="1" velocity="5" />
    <dynamics damping="0.01" friction="0.01" />
  </joint>
  <link name="ear_pitch_r_link">
    <inertial>
      <origin xyz="0.00212232030265 -0.095 -0.005" rpy="1.57079632679 0 0" />
      <mass value="0.0996513189719" />
      <inertia ixx="0.000217828609822" ixy="0" ixz="0" iyy="0.000194765642188" iyz="0" izz="3.53304433364e-05" />
    </inertial>
    <visual name="ear_r">
      <origin xyz="0 -0.095 -0.005" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.052" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="ear_inner_r">
      <origin xyz="0.011 -0.095 -0.005" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0403333333333" />
      </geometry>
      <material name="ear_inner" />
    </visual>
    <collision name="ear_r_collision">
      <origin xyz="0 -0.0975 -0.005" rpy="-1.57079632679 0 0" />
      <geometry>
        <cylinder radius="0.03" length="0.135" />
      </geometry>
    </collision>
    <collision name="ear_r_collision">
      <origin xyz="0 -0.165 -0.005" rpy="-1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
    <collision name="ear_r_collision">
      <origin xyz="0 -0.03 -0.005" rpy="-1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
  </link>
  <joint name="ear_pitch_r" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="ear_yaw_r_link" />
    <child link="ear_pitch_r_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.9" upper="0.8" effort="1" velocity="5" />
    <dynamics damping="0.01" friction="0.01" />
  </joint>
  <link name="ear_tip_r" />
  <joint name="ear_pitch_r_link_to_ear_tip_r" type="fixed">
    <origin xyz="0 -0.19 -0.005" rpy="0 0 0" />
    <parent link="ear_pitch_r_link" />
    <child link="ear_tip_r" />
  </joint>
  <link name="snout_link">
    <inertial>
      <origin xyz="0.02311747851 0 0.00329226361032" rpy="0 -1.53744816826 3.14159265359" />
      <mass value="0.0263139800665" />
      <inertia ixx="1.26926775225e-05" ixy="0" ixz="0" iyy="9.87313896375e-06" iyz="0" izz="6.02696518563e-06" />
    </inertial>
    <visual name="snout">
      <origin xyz="0.02 0 0.003" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0276666666667" />
      </geometry>
      <material name="cream" />
    </visual>
    <visual name="nose">
      <origin xyz="0.052 0 0.006" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.013" />
      </geometry>
      <material name="nose" />
    </visual>
  </link>
  <joint name="snout" type="revolute">
    <origin xyz="0.08 0 0.045" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="snout_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.25" upper="0.25" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="nose_tip" />
  <joint name="snout_link_to_nose_tip" type="fixed">
    <origin xyz="0.064 0 0.006" rpy="0 0 0" />
    <parent link="snout_link" />
    <child link="nose_tip" />
  </joint>
  <link name="lip_upper_l_link">
    <inertial>
      <origin xyz="0.025 0.015 0.002" rpy="1.67046497929 0.538227148812 0.591636129845" />
      <mass value="0.000561283553135" />
      <inertia ixx="4.38035219102e-08" ixy="0" ixz="0" iyy="4.38035219102e-08" iyz="0" izz="5.45111109474e-09" />
    </inertial>
    <visual name="lip_upper_l">
      <origin xyz="0.025 0.015 0.002" rpy="1.67046497929 0.538227148812 0.591636129845" />
      <geometry>
        <cylinder radius="0.0045" length="0.0234093998214" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_l">
      <origin xyz="0.019 0.025 0.003" rpy="1.67046497929 0.538227148812 0.591636129845" />
      <geometry>
        <sphere radius="0.0045" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_l">
      <origin xyz="0.031 0.005 0.001" rpy="1.67046497929 0.538227148812 0.591636129845" />
      <geometry>
        <sphere radius="0.0045" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_upper_l" type="revolute">
    <origin xyz="0.07 0.006 0.012" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="lip_upper_l_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="lip_upper_c_link">
    <inertial>
      <origin xyz="0.029 0 -0.022" rpy="1.57079632679 0 0" />
      <mass value="0.000675442420522" />
      <inertia ixx="5.12040332627e-08" ixy="0" ixz="0" iyy="5.12040332627e-08" iyz="0" izz="8.05033117482e-09" />
    </inertial>
    <visual name="lip_upper_c">
      <origin xyz="0.029 0 -0.022" rpy="1.57079632679 0 0" />
      <geometry>
        <cylinder radius="0.005" length="0.022" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_c">
      <origin xyz="0.029 0.011 -0.022" rpy="1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_c">
      <origin xyz="0.029 -0.011 -0.022" rpy="1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_upper_c" type="revolute">
    <origin xyz="0.075 0 0.035" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="lip_upper_c_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="lip_upper_mid" />
  <joint name="lip_upper_c_link_to_lip_upper_mid" type="fixed">
    <origin xyz="0.034 0 -0.022" rpy="0 0 0" />
    <parent link="lip_upper_c_link" />
    <child link="lip_upper_mid" />
  </joint>
  <link name="lip_upper_r_link">
    <inertial>
      <origin xyz="0.025 -0.015 0.002" rpy="-1.67046497929 0.538227148812 -0.591636129845" />
      <mass value="0.000561283553135" />
      <inertia ixx="4.38035219102e-08" ixy="0" ixz="0" iyy="4.38035219102e-08" iyz="0" izz="5.45111109474e-09" />
    </inertial>
    <visual name="lip_upper_r">
      <origin xyz="0.025 -0.015 0.002" rpy="-1.67046497929 0.538227148812 -0.591636129845" />
      <geometry>
        <cylinder radius="0.0045" length="0.0234093998214" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_r">
      <origin xyz="0.019 -0.025 0.003" rpy="-1.67046497929 0.538227148812 -0.591636129845" />
      <geometry>
        <sphere radius="0.0045" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_r">
      <origin xyz="0.031 -0.005 0.001" rpy="-1.67046497929 0.538227148812 -0.591636129845" />
      <geometry>
        <sphere radius="0.0045" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_upper_r" type="revolute">
    <origin xyz="0.07 -0.006 0.012" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="lip_upper_r_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="corner_raise_l_link">
    <inertial>
      <origin xyz="0 0.03 0" rpy="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08" />
    </inertial>
  </link>
  <joint name="corner_raise_l" type="revolute">
    <origin xyz="0.086 0.006 0.012" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="corner_raise_l_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.35" upper="0.35" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="corner_pull_l_link">
    <inertial>
      <origin xyz="0.026 0.015 0.0005" rpy="-1.67046497929 -0.87361015979 0.952573564689" />
      <mass value="0.000413241298661" />
      <inertia ixx="1.85773829542e-08" ixy="0" ixz="0" iyy="1.85773829542e-08" iyz="0" izz="3.95218326819e-09" />
    </inertial>
    <visual name="corner_l">
      <origin xyz="0.026 0.015 0.0005" rpy="-1.67046497929 -0.87361015979 0.952573564689" />
      <geometry>
        <cylinder radius="0.0045" length="0.0156524758425" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="corner_l">
      <origin xyz="0.032 0.01 0.001" rpy="-1.67046497929 -0.87361015979 0.952573564689" />
      <geometry>
        <sphere radius="0.0045" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="corner_l">
      <origin xyz="0.02 0.02 0" rpy="-1.67046497929 -0.87361015979 0.952573564689" />
      <geometry>
        <sphere radius="0.0045" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="corner_pull_l" type="revolute">
    <origin xyz="-0.02 0.01 0" rpy="0 0 0" />
    <parent link="corner_raise_l_link" />
    <child link="corner_pull_l_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="mouth_corner_l" />
  <joint name="corner_pull_l_link_to_mouth_corner_l" type="fixed">
    <origin xyz="0.02 0.02 0" rpy="0 0 0" />
    <parent link="corner_pull_l_link" />
    <child link="mouth_corner_l" />
  </joint>
  <link name="corner_raise_r_link">
    <inertial>
      <origin xyz="0 -0.03 0" rpy="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08" />
    </inertial>
  </link>
  <joint name="corner_raise_r" type="revolute">
    <origin xyz="0.086 -0.006 0.012" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="corner_raise_r_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.35" upper="0.35" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="corner_pull_r_link">
    <inertial>
      <origin xyz="0.026 -0.015 0.0005" rpy="1.67046497929 -0.87361015979 -0.952573564689" />
      <mass value="0.000413241298661" />
      <inertia ixx="1.85773829542e-08" ixy="0" ixz="0" iyy="1.85773829542e-08" iyz="0" izz="3.95218326819e-09" />
    </inertial>
    <visual name="corner_r">
      <origin xyz="0.026 -0.015 0.0005" rpy="1.67046497929 -0.87361015979 -0.952573564689" />
      <geometry>
        <cylinder radius="0.0045" length="0.0156524758425" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="corner_r">
      <origin xyz="0.032 -0.01 0.001" rpy="1.67046497929 -0.87361015979 -0.952573564689" />
      <geometry>
        <sphere radius="0.0045" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="corner_r">
      <origin xyz="0.02 -0.02 0" rpy="1.67046497929 -0.87361015979 -0.952573564689" />
      <geometry>
        <sphere radius="0.0045" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="corner_pull_r" type="revolute">
    <origin xyz="-0.02 -0.01 0" rpy="0 0 0" />
    <parent link="corner_raise_r_link" />
    <child link="corner_pull_r_link" />
    <axis xyz="0 0 -1" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="mouth_corner_r" />
  <joint name="corner_pull_r_link_to_mouth_corner_r" type="fixed">
    <origin xyz="0.02 -0.02 0" rpy="0 0 0" />
    <parent link="corner_pull_r_link" />
    <child link="mouth_corner_r" />
  </joint>
  <link name="jaw_link">
    <inertial>
      <origin xyz="0.040593429548 0 -0.0108131409039" rpy="0 -1.55261542676 3.14159265359" />
      <mass value="0.0264698030621" />
      <inertia ixx="1.43394367967e-05" ixy="0" ixz="0" iyy="9.77318442288e-06" iyz="0" izz="6.72336694359e-06" />
    </inertial>
    <visual name="jaw">
      <origin xyz="0.04 0 -0.012" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0296666666667" />
      </geometry>
      <material name="cream" />
    </visual>
    <visual name="tongue">
      <origin xyz="0.045 0 -0.002" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0166666666667" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="jaw" type="revolute">
    <origin xyz="0.035 0 0.012" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="jaw_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.05" upper="0.45" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="lip_lower_l_link">
    <inertial>
      <origin xyz="0.014 0.015 -0.0015" rpy="1.62075472252 0.539868879746 0.56611501975" />
      <mass value="0.000432462622942" />
      <inertia ixx="3.16854336616e-08" ixy="0" ixz="0" iyy="3.16854336616e-08" iyz="0" izz="3.33102134844e-09" />
    </inertial>
    <visual name="lip_lower_l">
      <origin xyz="0.014 0.015 -0.0015" rpy="1.62075472252 0.539868879746 0.56611501975" />
      <geometry>
        <cylinder radius="0.004" length="0.0233452350599" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_l">
      <origin xyz="0.008 0.025 -0.001" rpy="1.62075472252 0.539868879746 0.56611501975" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_l">
      <origin xyz="0.02 0.005 -0.002" rpy="1.62075472252 0.539868879746 0.56611501975" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_lower_l" type="revolute">
    <origin xyz="0.051 0.006 0" rpy="0 0 0" />
    <parent link="jaw_link" />
    <child link="lip_lower_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="lip_lower_c_link">
    <inertial>
      <origin xyz="0.029 0 0.008" rpy="1.57079632679 0 0" />
      <mass value="0.000496214559635" />
      <inertia ixx="3.08992170112e-08" ixy="0" ixz="0" iyy="3.08992170112e-08" iyz="0" izz="4.79228753555e-09" />
    </inertial>
    <visual name="lip_lower_c">
      <origin xyz="0.029 0 0.008" rpy="1.57079632679 0 0" />
      <geometry>
        <cylinder radius="0.0045" length="0.02" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_c">
      <origin xyz="0.029 0.01 0.008" rpy="1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.0045" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_c">
      <origin xyz="0.029 -0.01 0.008" rpy="1.57079632679 0 0" />
      <geometry>
        <sphere radius="0.0045" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_lower_c" type="revolute">
    <origin xyz="0.045 0 -0.01" rpy="0 0 0" />
    <parent link="jaw_link" />
    <child link="lip_lower_c_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="lip_lower_mid" />
  <joint name="lip_lower_c_link_to_lip_lower_mid" type="fixed">
    <origin xyz="0.034 0 0.006" rpy="0 0 0" />
    <parent link="lip_lower_c_link" />
    <child link="lip_lower_mid" />
  </joint>
  <link name="lip_lower_r_link">
    <inertial>
      <origin xyz="0.014 -0.015 -0.0015" rpy="-1.62075472252 0.539868879746 -0.56611501975" />
      <mass value="0.000432462622942" />
      <inertia ixx="3.16854336616e-08" ixy="0" ixz="0" iyy="3.16854336616e-08" iyz="0" izz="3.33102134844e-09" />
    </inertial>
    <visual name="lip_lower_r">
      <origin xyz="0.014 -0.015 -0.0015" rpy="-1.62075472252 0.539868879746 -0.56611501975" />
      <geometry>
        <cylinder radius="0.004" length="0.0233452350599" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_r">
      <origin xyz="0.008 -0.025 -0.001" rpy="-1.62075472252 0.539868879746 -0.56611501975" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_r">
      <origin xyz="0.02 -0.005 -0.002" rpy="-1.62075472252 0.539868879746 -0.56611501975" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_lower_r" type="revolute">
    <origin xyz="0.051 -0.006 0" rpy="0 0 0" />
    <parent link="jaw_link" />
    <child link="lip_lower_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="5" />
    <dynamics damping="0.002" friction="0.003" />
  </joint>
  <link name="shoulder_pitch_l_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.1" />
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="5e-05" iyz="0" izz="5e-05" />
    </inertial>
    <visual name="shoulder_l">
      <origin xyz="0 0.01 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="fur" />
    </visual>
  </link>
  <joint name="shoulder_pitch_l" type="revolute">
    <origin xyz="0 0.115 0.2" rpy="0 0 0" />
    <parent link="torso_roll_link" />
    <child link="shoulder_pitch_l_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-1" upper="2.6" effort="15" velocity="1.5" />
    <dynamics damping="0.3" friction="0.15" />
  </joint>
  <link name="shoulder_roll_l_link">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <mass value="0.08" />
      <inertia ixx="4e-05" ixy="0" ixz="0" iyy="4e-05" iyz="0" izz="4e-05" />
    </inertial>
  </link>
  <joint name="shoulder_roll_l" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="shoulder_pitch_l_link" />
    <child link="shoulder_roll_l_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.3" upper="1.6" effort="15" velocity="1.5" />
    <dynamics damping="0.3" friction="0.15" />
  </joint>
  <link name="shoulder_yaw_l_link">
    <inertial>
      <origin xyz="0.00208389715832 0 -0.0641317095174" rpy="0.00588634669991 0 1.57079632679" />
      <mass value="0.178301719373" />
      <inertia ixx="0.000349092499804" ixy="0" ixz="0" iyy="0.000343559272897" iyz="0" izz="8.27483427016e-05" />
    </inertial>
    <visual name="upper_arm_l">
      <origin xyz="0 0 -0.065" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.032" length="0.11" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="upper_arm_l">
      <origin xyz="0 0 -0.12" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="upper_arm_l">
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="bicep_l">
      <origin xyz="0.012 0 -0.06" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
      <material name="fur" />
    </visual>
    <collision name="upper_arm_l_collision">
      <origin xyz="0 0 -0.0675" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.03" length="0.095" />
      </geometry>
    </collision>
    <collision name="upper_arm_l_collision">
      <origin xyz="0 0 -0.115" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
    <collision name="upper_arm_l_collision">
      <origin xyz="0 0 -0.02" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
  </link>
  <joint name="shoulder_yaw_l" type="revolute">
    <origin xyz="0 0.015 0" rpy="0 0 0" />
    <parent link="shoulder_roll_l_link" />
    <child link="shoulder_yaw_l_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.2" upper="1.2" effort="15" velocity="1.5" />
    <dynamics damping="0.3" friction="0.15" />
  </joint>
  <link name="elbow_l_link">
    <inertial>
      <origin xyz="0 0 -0.02315746478" rpy="0 0 0" />
      <mass value="0.0815280992718" />
      <inertia ixx="7.35732611283e-05" ixy="0" ixz="0" iyy="7.35732611283e-05" iyz="0" izz="2.53903488104e-05" />
    </inertial>
    <visual name="elbow_l">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.028" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="forearm_upper_l">
      <origin xyz="0 0 -0.035" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.026" length="0.05" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="forearm_upper_l">
      <origin xyz="0 0 -0.06" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.026" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="forearm_upper_l">
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.026" />
      </geometry>
      <material name="fur" />
    </visual>
    <collision name="forearm_l_collision">
      <origin xyz="0 0 -0.06" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.025" length="0.1" />
      </geometry>
    </collision>
    <collision name="forearm_l_collision">
      <origin xyz="0 0 -0.11" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.025" />
      </geometry>
    </collision>
    <collision name="forearm_l_collision">
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.025" />
      </geometry>
    </collision>
  </link>
  <joint name="elbow_l" type="revolute">
    <origin xyz="0 0 -0.13" rpy="0 0 0" />
    <parent link="shoulder_yaw_l_link" />
    <child link="elbow_l_link" />
    <axis xyz="0 -1 0" />
    <limit lower="0" upper="2.3" effort="8" velocity="1.5" />
    <dynamics damping="0.2" friction="0.08" />
  </joint>
  <link name="forearm_roll_l_link">
    <inertial>
      <origin xyz="0.000857193880588 0 -0.0257143282338" rpy="-0.0101738208909 0 1.57079632679" />
      <mass value="0.0422204919901" />
      <inertia ixx="2.51152510256e-05" ixy="0" ixz="0" iyy="2.4718383622e-05" iyz="0" izz="9.47198962063e-06" />
    </inertial>
    <visual name="forearm_lower_l">
      <origin xyz="0 0 -0.025" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.022" length="0.05" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="forearm_lower_l">
      <origin xyz="0 0 -0.05" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.022" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="forearm_lower_l">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.022" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="cuff_l">
      <origin xyz="0.006 0 -0.03" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="cream" />
    </visual>
  </link>
  <joint name="forearm_roll_l" type="revolute">
    <origin xyz="0 0 -0.06" rpy="0 0 0" />
    <parent link="elbow_l_link" />
    <child link="forearm_roll_l_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.5" upper="1.5" effort="3" velocity="1.5" />
    <dynamics damping="0.05" friction="0.03" />
  </joint>
  <link name="wrist_pitch_l_link">
    <inertial>
      <origin xyz="0 0 -0.005" rpy="0 0 0" />
      <mass value="0.02" />
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="4e-06" iyz="0" izz="4e-06" />
    </inertial>
  </link>
  <joint name="wrist_pitch_l" type="revolute">
    <origin xyz="0 0 -0.06" rpy="0 0 0" />
    <parent link="forearm_roll_l_link" />
    <child link="wrist_pitch_l_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-1" upper="1" effort="3" velocity="1.5" />
    <dynamics damping="0.05" friction="0.03" />
  </joint>
  <link name="wrist_yaw_l_link">
    <inertial>
      <origin xyz="0 0 -0.028" rpy="0 0 0" />
      <mass value="0.0151008" />
      <inertia ixx="4.0117792e-06" ixy="0" ixz="0" iyy="5.838976e-06" iyz="0" izz="3.045328e-06" />
    </inertial>
    <visual name="palm_l">
      <origin xyz="0 0 -0.028" rpy="0 0 0" />
      <geometry>
        <box size="0.044 0.022 0.052" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="palm_l_collision">
      <origin xyz="0 0 -0.028" rpy="0 0 0" />
      <geometry>
        <box size="0.044 0.022 0.052" />
      </geometry>
    </collision>
  </link>
  <joint name="wrist_yaw_l" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="wrist_pitch_l_link" />
    <child link="wrist_yaw_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.6" upper="0.6" effort="3" velocity="1.5" />
    <dynamics damping="0.05" friction="0.03" />
  </joint>
  <link name="palm_l" />
  <joint name="wrist_yaw_l_link_to_palm_l" type="fixed">
    <origin xyz="0 -0.011 -0.03" rpy="0 1.57079632679 0" />
    <parent link="wrist_yaw_l_link" />
    <child link="palm_l" />
  </joint>
  <link name="thumb_abduct_l_link">
    <inertial>
      <origin xyz="0.006 -0.003 -0.006" rpy="-0.463647609001 -0.729727656227 0.179853499792" />
      <mass value="0.00106185831691" />
      <inertia ixx="7.58501987307e-08" ixy="0" ixz="0" iyy="7.58501987307e-08" iyz="0" izz="2.09736927434e-08" />
    </inertial>
    <visual name="thumb_base_l">
      <origin xyz="0.006 -0.003 -0.006" rpy="-0.463647609001 -0.729727656227 0.179853499792" />
      <geometry>
        <cylinder radius="0.0065" length="0.018" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="thumb_base_l">
      <origin xyz="0.012 -0.006 -0.012" rpy="-0.463647609001 -0.729727656227 0.179853499792" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="thumb_base_l">
      <origin xyz="0 0 0" rpy="-0.463647609001 -0.729727656227 0.179853499792" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
  </link>
  <joint name="thumb_abduct_l" type="revolute">
    <origin xyz="0.022 -0.004 -0.012" rpy="0 0 0" />
    <parent link="wrist_yaw_l_link" />
    <child link="thumb_abduct_l_link" />
    <axis xyz="0 0 -1" />
    <limit lower="0" upper="1.2" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="thumb_flex_l_link">
    <inertial>
      <origin xyz="0.003 -0.002 -0.008" rpy="-0.244978663127 -0.348918557301 0.0433881824889" />
      <mass value="0.000866888660217" />
      <inertia ixx="5.61696644156e-08" ixy="0" ixz="0" iyy="5.61696644156e-08" iyz="0" izz="1.46268349049e-08" />
    </inertial>
    <visual name="thumb_tip_l">
      <origin xyz="0.003 -0.002 -0.008" rpy="-0.244978663127 -0.348918557301 0.0433881824889" />
      <geometry>
        <cylinder radius="0.006" length="0.0175499287748" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="thumb_tip_l">
      <origin xyz="0.006 -0.004 -0.016" rpy="-0.244978663127 -0.348918557301 0.0433881824889" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="thumb_tip_l">
      <origin xyz="0 0 0" rpy="-0.244978663127 -0.348918557301 0.0433881824889" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="thumb_l_collision">
      <origin xyz="0.003 -0.002 -0.008" rpy="-0.244978663127 -0.348918557301 0.0433881824889" />
      <geometry>
        <cylinder radius="0.006" length="0.0175499287748" />
      </geometry>
    </collision>
    <collision name="thumb_l_collision">
      <origin xyz="0.006 -0.004 -0.016" rpy="-0.244978663127 -0.348918557301 0.0433881824889" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="thumb_l_collision">
      <origin xyz="0 0 0" rpy="-0.244978663127 -0.348918557301 0.0433881824889" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="thumb_flex_l" type="revolute">
    <origin xyz="0.012 -0.006 -0.012" rpy="0 0 0" />
    <parent link="thumb_abduct_l_link" />
    <child link="thumb_flex_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="index_flex_l_link">
    <inertial>
      <origin xyz="0 0 -0.012" rpy="0 0 0" />
      <mass value="0.00130077643822" />
      <inertia ixx="1.31682377203e-07" ixy="0" ixz="0" iyy="1.31682377203e-07" iyz="0" izz="2.6020838056e-08" />
    </inertial>
    <visual name="index_base_l">
      <origin xyz="0 0 -0.012" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0065" length="0.024" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="index_base_l">
      <origin xyz="0 0 -0.024" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="index_base_l">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="index_base_l_collision">
      <origin xyz="0 0 -0.012" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.024" />
      </geometry>
    </collision>
    <collision name="index_base_l_collision">
      <origin xyz="0 0 -0.024" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="index_base_l_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="index_flex_l" type="revolute">
    <origin xyz="0.014 0 -0.054" rpy="0 0 0" />
    <parent link="wrist_yaw_l_link" />
    <child link="index_flex_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="index_curl_l_link">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <mass value="0.000882159217128" />
      <inertia ixx="5.88739489831e-08" ixy="0" ixz="0" iyy="5.88739489831e-08" iyz="0" izz="1.49017049293e-08" />
    </inertial>
    <visual name="index_tip_l">
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.018" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="index_tip_l">
      <origin xyz="0 0 -0.018" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="index_tip_l">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="index_tip_l_collision">
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.018" />
      </geometry>
    </collision>
    <collision name="index_tip_l_collision">
      <origin xyz="0 0 -0.018" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="index_tip_l_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="index_curl_l" type="revolute">
    <origin xyz="0 0 -0.024" rpy="0 0 0" />
    <parent link="index_flex_l_link" />
    <child link="index_curl_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="index_tip_l" />
  <joint name="index_curl_l_link_to_index_tip_l" type="fixed">
    <origin xyz="0 0 -0.024" rpy="0 1.57079632679 0" />
    <parent link="index_curl_l_link" />
    <child link="index_tip_l" />
  </joint>
  <link name="middle_flex_l_link">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <mass value="0.00114149769068" />
      <inertia ixx="9.21248365911e-08" ixy="0" ixz="0" iyy="9.21248365911e-08" iyz="0" izz="2.26560745142e-08" />
    </inertial>
    <visual name="middle_base_l">
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0065" length="0.02" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="middle_base_l">
      <origin xyz="0 0 -0.02" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="middle_base_l">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="middle_base_l_collision">
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.02" />
      </geometry>
    </collision>
    <collision name="middle_base_l_collision">
      <origin xyz="0 0 -0.02" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="middle_base_l_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="middle_flex_l" type="revolute">
    <origin xyz="0 0 -0.054" rpy="0 0 0" />
    <parent link="wrist_yaw_l_link" />
    <child link="middle_flex_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="middle_curl_l_link">
    <inertial>
      <origin xyz="0 0 -0.008" rpy="0 0 0" />
      <mass value="0.00081430081581" />
      <inertia ixx="4.7518976496e-08" ixy="0" ixz="0" iyy="4.7518976496e-08" iyz="0" izz="1.36802537056e-08" />
    </inertial>
    <visual name="middle_tip_l">
      <origin xyz="0 0 -0.008" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.016" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="middle_tip_l">
      <origin xyz="0 0 -0.016" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="middle_tip_l">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="middle_tip_l_collision">
      <origin xyz="0 0 -0.008" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.016" />
      </geometry>
    </collision>
    <collision name="middle_tip_l_collision">
      <origin xyz="0 0 -0.016" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="middle_tip_l_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="middle_curl_l" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0" />
    <parent link="middle_flex_l_link" />
    <child link="middle_curl_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="ring_flex_l_link">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <mass value="0.00106185831691" />
      <inertia ixx="7.58501987307e-08" ixy="0" ixz="0" iyy="7.58501987307e-08" iyz="0" izz="2.09736927434e-08" />
    </inertial>
    <visual name="ring_base_l">
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0065" length="0.018" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="ring_base_l">
      <origin xyz="0 0 -0.018" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="ring_base_l">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="ring_base_l_collision">
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.018" />
      </geometry>
    </collision>
    <collision name="ring_base_l_collision">
      <origin xyz="0 0 -0.018" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="ring_base_l_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="ring_flex_l" type="revolute">
    <origin xyz="-0.014 0 -0.054" rpy="0 0 0" />
    <parent link="wrist_yaw_l_link" />
    <child link="ring_flex_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="ring_curl_l_link">
    <inertial>
      <origin xyz="0 0 -0.007" rpy="0 0 0" />
      <mass value="0.000746442414493" />
      <inertia ixx="3.77926056404e-08" ixy="0" ixz="0" iyy="3.77926056404e-08" iyz="0" izz="1.24588024819e-08" />
    </inertial>
    <visual name="ring_tip_l">
      <origin xyz="0 0 -0.007" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.014" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="ring_tip_l">
      <origin xyz="0 0 -0.014" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="ring_tip_l">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="ring_tip_l_collision">
      <origin xyz="0 0 -0.007" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.014" />
      </geometry>
    </collision>
    <collision name="ring_tip_l_collision">
      <origin xyz="0 0 -0.014" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="ring_tip_l_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="ring_curl_l" type="revolute">
    <origin xyz="0 0 -0.018" rpy="0 0 0" />
    <parent link="ring_flex_l_link" />
    <child link="ring_curl_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="shoulder_pitch_r_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.1" />
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="5e-05" iyz="0" izz="5e-05" />
    </inertial>
    <visual name="shoulder_r">
      <origin xyz="0 -0.01 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="fur" />
    </visual>
  </link>
  <joint name="shoulder_pitch_r" type="revolute">
    <origin xyz="0 -0.115 0.2" rpy="0 0 0" />
    <parent link="torso_roll_link" />
    <child link="shoulder_pitch_r_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-1" upper="2.6" effort="15" velocity="1.5" />
    <dynamics damping="0.3" friction="0.15" />
  </joint>
  <link name="shoulder_roll_r_link">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <mass value="0.08" />
      <inertia ixx="4e-05" ixy="0" ixz="0" iyy="4e-05" iyz="0" izz="4e-05" />
    </inertial>
  </link>
  <joint name="shoulder_roll_r" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="shoulder_pitch_r_link" />
    <child link="shoulder_roll_r_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.3" upper="1.6" effort="15" velocity="1.5" />
    <dynamics damping="0.3" friction="0.15" />
  </joint>
  <link name="shoulder_yaw_r_link">
    <inertial>
      <origin xyz="0.00208389715832 0 -0.0641317095174" rpy="0.00588634669991 0 1.57079632679" />
      <mass value="0.178301719373" />
      <inertia ixx="0.000349092499804" ixy="0" ixz="0" iyy="0.000343559272897" iyz="0" izz="8.27483427016e-05" />
    </inertial>
    <visual name="upper_arm_r">
      <origin xyz="0 0 -0.065" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.032" length="0.11" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="upper_arm_r">
      <origin xyz="0 0 -0.12" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="upper_arm_r">
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.032" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="bicep_r">
      <origin xyz="0.012 0 -0.06" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
      <material name="fur" />
    </visual>
    <collision name="upper_arm_r_collision">
      <origin xyz="0 0 -0.0675" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.03" length="0.095" />
      </geometry>
    </collision>
    <collision name="upper_arm_r_collision">
      <origin xyz="0 0 -0.115" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
    <collision name="upper_arm_r_collision">
      <origin xyz="0 0 -0.02" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
  </link>
  <joint name="shoulder_yaw_r" type="revolute">
    <origin xyz="0 -0.015 0" rpy="0 0 0" />
    <parent link="shoulder_roll_r_link" />
    <child link="shoulder_yaw_r_link" />
    <axis xyz="0 0 -1" />
    <limit lower="-1.2" upper="1.2" effort="15" velocity="1.5" />
    <dynamics damping="0.3" friction="0.15" />
  </joint>
  <link name="elbow_r_link">
    <inertial>
      <origin xyz="0 0 -0.02315746478" rpy="0 0 0" />
      <mass value="0.0815280992718" />
      <inertia ixx="7.35732611283e-05" ixy="0" ixz="0" iyy="7.35732611283e-05" iyz="0" izz="2.53903488104e-05" />
    </inertial>
    <visual name="elbow_r">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.028" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="forearm_upper_r">
      <origin xyz="0 0 -0.035" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.026" length="0.05" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="forearm_upper_r">
      <origin xyz="0 0 -0.06" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.026" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="forearm_upper_r">
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.026" />
      </geometry>
      <material name="fur" />
    </visual>
    <collision name="forearm_r_collision">
      <origin xyz="0 0 -0.06" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.025" length="0.1" />
      </geometry>
    </collision>
    <collision name="forearm_r_collision">
      <origin xyz="0 0 -0.11" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.025" />
      </geometry>
    </collision>
    <collision name="forearm_r_collision">
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.025" />
      </geometry>
    </collision>
  </link>
  <joint name="elbow_r" type="revolute">
    <origin xyz="0 0 -0.13" rpy="0 0 0" />
    <parent link="shoulder_yaw_r_link" />
    <child link="elbow_r_link" />
    <axis xyz="0 -1 0" />
    <limit lower="0" upper="2.3" effort="8" velocity="1.5" />
    <dynamics damping="0.2" friction="0.08" />
  </joint>
  <link name="forearm_roll_r_link">
    <inertial>
      <origin xyz="0.000857193880588 0 -0.0257143282338" rpy="-0.0101738208909 0 1.57079632679" />
      <mass value="0.0422204919901" />
      <inertia ixx="2.51152510256e-05" ixy="0" ixz="0" iyy="2.4718383622e-05" iyz="0" izz="9.47198962063e-06" />
    </inertial>
    <visual name="forearm_lower_r">
      <origin xyz="0 0 -0.025" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.022" length="0.05" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="forearm_lower_r">
      <origin xyz="0 0 -0.05" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.022" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="forearm_lower_r">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.022" />
      </geometry>
      <material name="fur" />
    </visual>
    <visual name="cuff_r">
      <origin xyz="0.006 0 -0.03" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.018" />
      </geometry>
      <material name="cream" />
    </visual>
  </link>
  <joint name="forearm_roll_r" type="revolute">
    <origin xyz="0 0 -0.06" rpy="0 0 0" />
    <parent link="elbow_r_link" />
    <child link="forearm_roll_r_link" />
    <axis xyz="0 0 -1" />
    <limit lower="-1.5" upper="1.5" effort="3" velocity="1.5" />
    <dynamics damping="0.05" friction="0.03" />
  </joint>
  <link name="wrist_pitch_r_link">
    <inertial>
      <origin xyz="0 0 -0.005" rpy="0 0 0" />
      <mass value="0.02" />
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="4e-06" iyz="0" izz="4e-06" />
    </inertial>
  </link>
  <joint name="wrist_pitch_r" type="revolute">
    <origin xyz="0 0 -0.06" rpy="0 0 0" />
    <parent link="forearm_roll_r_link" />
    <child link="wrist_pitch_r_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-1" upper="1" effort="3" velocity="1.5" />
    <dynamics damping="0.05" friction="0.03" />
  </joint>
  <link name="wrist_yaw_r_link">
    <inertial>
      <origin xyz="0 0 -0.028" rpy="0 0 0" />
      <mass value="0.0151008" />
      <inertia ixx="4.0117792e-06" ixy="0" ixz="0" iyy="5.838976e-06" iyz="0" izz="3.045328e-06" />
    </inertial>
    <visual name="palm_r">
      <origin xyz="0 0 -0.028" rpy="0 0 0" />
      <geometry>
        <box size="0.044 0.022 0.052" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="palm_r_collision">
      <origin xyz="0 0 -0.028" rpy="0 0 0" />
      <geometry>
        <box size="0.044 0.022 0.052" />
      </geometry>
    </collision>
  </link>
  <joint name="wrist_yaw_r" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="wrist_pitch_r_link" />
    <child link="wrist_yaw_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.6" upper="0.6" effort="3" velocity="1.5" />
    <dynamics damping="0.05" friction="0.03" />
  </joint>
  <link name="palm_r" />
  <joint name="wrist_yaw_r_link_to_palm_r" type="fixed">
    <origin xyz="0 0.011 -0.03" rpy="0 1.57079632679 0" />
    <parent link="wrist_yaw_r_link" />
    <child link="palm_r" />
  </joint>
  <link name="thumb_abduct_r_link">
    <inertial>
      <origin xyz="0.006 0.003 -0.006" rpy="0.463647609001 -0.729727656227 -0.179853499792" />
      <mass value="0.00106185831691" />
      <inertia ixx="7.58501987307e-08" ixy="0" ixz="0" iyy="7.58501987307e-08" iyz="0" izz="2.09736927434e-08" />
    </inertial>
    <visual name="thumb_base_r">
      <origin xyz="0.006 0.003 -0.006" rpy="0.463647609001 -0.729727656227 -0.179853499792" />
      <geometry>
        <cylinder radius="0.0065" length="0.018" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="thumb_base_r">
      <origin xyz="0.012 0.006 -0.012" rpy="0.463647609001 -0.729727656227 -0.179853499792" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="thumb_base_r">
      <origin xyz="0 0 0" rpy="0.463647609001 -0.729727656227 -0.179853499792" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
  </link>
  <joint name="thumb_abduct_r" type="revolute">
    <origin xyz="0.022 0.004 -0.012" rpy="0 0 0" />
    <parent link="wrist_yaw_r_link" />
    <child link="thumb_abduct_r_link" />
    <axis xyz="0 0 1" />
    <limit lower="0" upper="1.2" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="thumb_flex_r_link">
    <inertial>
      <origin xyz="0.003 0.002 -0.008" rpy="0.244978663127 -0.348918557301 -0.0433881824889" />
      <mass value="0.000866888660217" />
      <inertia ixx="5.61696644156e-08" ixy="0" ixz="0" iyy="5.61696644156e-08" iyz="0" izz="1.46268349049e-08" />
    </inertial>
    <visual name="thumb_tip_r">
      <origin xyz="0.003 0.002 -0.008" rpy="0.244978663127 -0.348918557301 -0.0433881824889" />
      <geometry>
        <cylinder radius="0.006" length="0.0175499287748" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="thumb_tip_r">
      <origin xyz="0.006 0.004 -0.016" rpy="0.244978663127 -0.348918557301 -0.0433881824889" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="thumb_tip_r">
      <origin xyz="0 0 0" rpy="0.244978663127 -0.348918557301 -0.0433881824889" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="thumb_r_collision">
      <origin xyz="0.003 0.002 -0.008" rpy="0.244978663127 -0.348918557301 -0.0433881824889" />
      <geometry>
        <cylinder radius="0.006" length="0.0175499287748" />
      </geometry>
    </collision>
    <collision name="thumb_r_collision">
      <origin xyz="0.006 0.004 -0.016" rpy="0.244978663127 -0.348918557301 -0.0433881824889" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="thumb_r_collision">
      <origin xyz="0 0 0" rpy="0.244978663127 -0.348918557301 -0.0433881824889" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="thumb_flex_r" type="revolute">
    <origin xyz="0.012 0.006 -0.012" rpy="0 0 0" />
    <parent link="thumb_abduct_r_link" />
    <child link="thumb_flex_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="index_flex_r_link">
    <inertial>
      <origin xyz="0 0 -0.012" rpy="0 0 0" />
      <mass value="0.00130077643822" />
      <inertia ixx="1.31682377203e-07" ixy="0" ixz="0" iyy="1.31682377203e-07" iyz="0" izz="2.6020838056e-08" />
    </inertial>
    <visual name="index_base_r">
      <origin xyz="0 0 -0.012" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0065" length="0.024" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="index_base_r">
      <origin xyz="0 0 -0.024" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="index_base_r">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="index_base_r_collision">
      <origin xyz="0 0 -0.012" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.024" />
      </geometry>
    </collision>
    <collision name="index_base_r_collision">
      <origin xyz="0 0 -0.024" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="index_base_r_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="index_flex_r" type="revolute">
    <origin xyz="0.014 0 -0.054" rpy="0 0 0" />
    <parent link="wrist_yaw_r_link" />
    <child link="index_flex_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="index_curl_r_link">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <mass value="0.000882159217128" />
      <inertia ixx="5.88739489831e-08" ixy="0" ixz="0" iyy="5.88739489831e-08" iyz="0" izz="1.49017049293e-08" />
    </inertial>
    <visual name="index_tip_r">
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.018" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="index_tip_r">
      <origin xyz="0 0 -0.018" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="index_tip_r">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="index_tip_r_collision">
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.018" />
      </geometry>
    </collision>
    <collision name="index_tip_r_collision">
      <origin xyz="0 0 -0.018" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="index_tip_r_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="index_curl_r" type="revolute">
    <origin xyz="0 0 -0.024" rpy="0 0 0" />
    <parent link="index_flex_r_link" />
    <child link="index_curl_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="index_tip_r" />
  <joint name="index_curl_r_link_to_index_tip_r" type="fixed">
    <origin xyz="0 0 -0.024" rpy="0 1.57079632679 0" />
    <parent link="index_curl_r_link" />
    <child link="index_tip_r" />
  </joint>
  <link name="middle_flex_r_link">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <mass value="0.00114149769068" />
      <inertia ixx="9.21248365911e-08" ixy="0" ixz="0" iyy="9.21248365911e-08" iyz="0" izz="2.26560745142e-08" />
    </inertial>
    <visual name="middle_base_r">
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0065" length="0.02" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="middle_base_r">
      <origin xyz="0 0 -0.02" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="middle_base_r">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="middle_base_r_collision">
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.02" />
      </geometry>
    </collision>
    <collision name="middle_base_r_collision">
      <origin xyz="0 0 -0.02" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="middle_base_r_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="middle_flex_r" type="revolute">
    <origin xyz="0 0 -0.054" rpy="0 0 0" />
    <parent link="wrist_yaw_r_link" />
    <child link="middle_flex_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="middle_curl_r_link">
    <inertial>
      <origin xyz="0 0 -0.008" rpy="0 0 0" />
      <mass value="0.00081430081581" />
      <inertia ixx="4.7518976496e-08" ixy="0" ixz="0" iyy="4.7518976496e-08" iyz="0" izz="1.36802537056e-08" />
    </inertial>
    <visual name="middle_tip_r">
      <origin xyz="0 0 -0.008" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.016" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="middle_tip_r">
      <origin xyz="0 0 -0.016" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="middle_tip_r">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="middle_tip_r_collision">
      <origin xyz="0 0 -0.008" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.016" />
      </geometry>
    </collision>
    <collision name="middle_tip_r_collision">
      <origin xyz="0 0 -0.016" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="middle_tip_r_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="middle_curl_r" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0" />
    <parent link="middle_flex_r_link" />
    <child link="middle_curl_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="ring_flex_r_link">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <mass value="0.00106185831691" />
      <inertia ixx="7.58501987307e-08" ixy="0" ixz="0" iyy="7.58501987307e-08" iyz="0" izz="2.09736927434e-08" />
    </inertial>
    <visual name="ring_base_r">
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.0065" length="0.018" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="ring_base_r">
      <origin xyz="0 0 -0.018" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="ring_base_r">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0065" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="ring_base_r_collision">
      <origin xyz="0 0 -0.009" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.018" />
      </geometry>
    </collision>
    <collision name="ring_base_r_collision">
      <origin xyz="0 0 -0.018" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="ring_base_r_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="ring_flex_r" type="revolute">
    <origin xyz="-0.014 0 -0.054" rpy="0 0 0" />
    <parent link="wrist_yaw_r_link" />
    <child link="ring_flex_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
  <link name="ring_curl_r_link">
    <inertial>
      <origin xyz="0 0 -0.007" rpy="0 0 0" />
      <mass value="0.000746442414493" />
      <inertia ixx="3.77926056404e-08" ixy="0" ixz="0" iyy="3.77926056404e-08" iyz="0" izz="1.24588024819e-08" />
    </inertial>
    <visual name="ring_tip_r">
      <origin xyz="0 0 -0.007" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.014" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="ring_tip_r">
      <origin xyz="0 0 -0.014" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <visual name="ring_tip_r">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
      <material name="skin" />
    </visual>
    <collision name="ring_tip_r_collision">
      <origin xyz="0 0 -0.007" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.006" length="0.014" />
      </geometry>
    </collision>
    <collision name="ring_tip_r_collision">
      <origin xyz="0 0 -0.014" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
    <collision name="ring_tip_r_collision">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.006" />
      </geometry>
    </collision>
  </link>
  <joint name="ring_curl_r" type="revolute">
    <origin xyz="0 0 -0.018" rpy="0 0 0" />
    <parent link="ring_flex_r_link" />
    <child link="ring_curl_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="3" />
    <dynamics damping="0.005" friction="0.006" />
  </joint>
</robot>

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
    <limit lower="-0.6" upper="0.6" effort="30" velocity="10" />
    <dynamics damping="2" friction="0" />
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
    <limit lower="-0.3" upper="0.5" effort="30" velocity="10" />
    <dynamics damping="2" friction="0" />
  </joint>
  <link name="chest">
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
    <child link="chest" />
    <axis xyz="1 0 0" />
    <limit lower="-0.3" upper="0.3" effort="30" velocity="10" />
    <dynamics damping="2" friction="0" />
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
    <parent link="chest" />
    <child link="neck_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.2" upper="1.2" effort="8" velocity="10" />
    <dynamics damping="0.3" friction="0" />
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
    <limit lower="-0.5" upper="0.6" effort="8" velocity="10" />
    <dynamics damping="0.3" friction="0" />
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
    <limit lower="-0.4" upper="0.4" effort="8" velocity="10" />
    <dynamics damping="0.3" friction="0" />
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0.017991533396 0 0.0595233167585" rpy="3.14159265359 -1.01989096584 0" />
      <mass value="0.748050909932" />
      <inertia ixx="0.00215846407128" ixy="0" ixz="0" iyy="0.00190903545963" iyz="0" izz="0.00175551647771" />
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
      <origin xyz="0.075 0 0.028" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.036" />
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
    <child link="head" />
    <axis xyz="0 1 0" />
    <limit lower="-0.5" upper="0.5" effort="8" velocity="10" />
    <dynamics damping="0.3" friction="0" />
  </joint>
  <link name="head_gaze" />
  <joint name="head_to_head_gaze" type="fixed">
    <origin xyz="0.07 0 0.07" rpy="0 0 0" />
    <parent link="head" />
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
    <parent link="head" />
    <child link="eye_pan_l_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.7" upper="0.7" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="eye_l">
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
    <child link="eye_l" />
    <axis xyz="0 1 0" />
    <limit lower="-0.6" upper="0.6" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="gaze_l" />
  <joint name="eye_l_to_gaze_l" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="eye_l" />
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
    <parent link="head" />
    <child link="eye_pan_r_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.7" upper="0.7" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="eye_r">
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
    <child link="eye_r" />
    <axis xyz="0 1 0" />
    <limit lower="-0.6" upper="0.6" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="gaze_r" />
  <joint name="eye_r_to_gaze_r" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="eye_r" />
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
    <parent link="head" />
    <child link="lid_upper_l_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.3" upper="1.1" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0" />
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
    <parent link="head" />
    <child link="lid_lower_l_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.3" upper="0.8" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0" />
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
    <parent link="head" />
    <child link="lid_upper_r_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.3" upper="1.1" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0" />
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
    <parent link="head" />
    <child link="lid_lower_r_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.3" upper="0.8" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0" />
  </joint>
  <link name="brow_inner_l_link">
    <inertial>
      <origin xyz="0 -0.009 0" rpy="-1.57079632679 0 0" />
      <mass value="0.000351858377202" />
      <inertia ixx="1.76150356724e-08" ixy="0" ixz="0" iyy="1.76150356724e-08" iyz="0" izz="2.68618738253e-09" />
    </inertial>
    <visual name="brow_inner_l">
      <origin xyz="0 -0.009 0" rpy="-1.57079632679 0 0" />
      <geometry>
        <cylinder radius="0.004" length="0.018" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_inner_l">
      <origin xyz="0 -0.018 0" rpy="-1.57079632679 0 0" />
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
    <parent link="head" />
    <child link="brow_inner_l_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.4" upper="0.4" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0" />
  </joint>
  <link name="brow_outer_l_link">
    <inertial>
      <origin xyz="-0.002 0.009 0" rpy="1.57079632679 0.218668945874 0.218668945874" />
      <mass value="0.000358479682042" />
      <inertia ixx="1.8565705529e-08" ixy="0" ixz="0" iyy="1.8565705529e-08" iyz="0" izz="2.73915782125e-09" />
    </inertial>
    <visual name="brow_outer_l">
      <origin xyz="-0.002 0.009 0" rpy="1.57079632679 0.218668945874 0.218668945874" />
      <geometry>
        <cylinder radius="0.004" length="0.0184390889146" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_outer_l">
      <origin xyz="-0.004 0.018 0" rpy="1.57079632679 0.218668945874 0.218668945874" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_outer_l">
      <origin xyz="0 0 0" rpy="1.57079632679 0.218668945874 0.218668945874" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
  </link>
  <joint name="brow_outer_l" type="revolute">
    <origin xyz="0.082 0.033 0.097" rpy="0 0 0" />
    <parent link="head" />
    <child link="brow_outer_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.4" upper="0.4" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0" />
  </joint>
  <link name="brow_inner_r_link">
    <inertial>
      <origin xyz="0 0.009 0" rpy="1.57079632679 0 0" />
      <mass value="0.000351858377202" />
      <inertia ixx="1.76150356724e-08" ixy="0" ixz="0" iyy="1.76150356724e-08" iyz="0" izz="2.68618738253e-09" />
    </inertial>
    <visual name="brow_inner_r">
      <origin xyz="0 0.009 0" rpy="1.57079632679 0 0" />
      <geometry>
        <cylinder radius="0.004" length="0.018" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_inner_r">
      <origin xyz="0 0.018 0" rpy="1.57079632679 0 0" />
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
    <parent link="head" />
    <child link="brow_inner_r_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.4" upper="0.4" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0" />
  </joint>
  <link name="brow_outer_r_link">
    <inertial>
      <origin xyz="-0.002 -0.009 0" rpy="-1.57079632679 0.218668945874 -0.218668945874" />
      <mass value="0.000358479682042" />
      <inertia ixx="1.8565705529e-08" ixy="0" ixz="0" iyy="1.8565705529e-08" iyz="0" izz="2.73915782125e-09" />
    </inertial>
    <visual name="brow_outer_r">
      <origin xyz="-0.002 -0.009 0" rpy="-1.57079632679 0.218668945874 -0.218668945874" />
      <geometry>
        <cylinder radius="0.004" length="0.0184390889146" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_outer_r">
      <origin xyz="-0.004 -0.018 0" rpy="-1.57079632679 0.218668945874 -0.218668945874" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
    <visual name="brow_outer_r">
      <origin xyz="0 0 0" rpy="-1.57079632679 0.218668945874 -0.218668945874" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="dark_fur" />
    </visual>
  </link>
  <joint name="brow_outer_r" type="revolute">
    <origin xyz="0.082 -0.033 0.097" rpy="0 0 0" />
    <parent link="head" />
    <child link="brow_outer_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.4" upper="0.4" effort="0.1" velocity="10" />
    <dynamics damping="0.001" friction="0" />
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
    <parent link="head" />
    <child link="ear_yaw_l_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.6" upper="0.6" effort="1" velocity="10" />
    <dynamics damping="0.01" friction="0" />
  </joint>
  <link name="ear_l">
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
  </link>
  <joint name="ear_pitch_l" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="ear_yaw_l_link" />
    <child link="ear_l" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.9" upper="0.8" effort="1" velocity="10" />
    <dynamics damping="0.01" friction="0" />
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
    <parent link="head" />
    <child link="ear_yaw_r_link" />
    <axis xyz="0 0 -1" />
    <limit lower="-0.6" upper="0.6" effort="1" velocity="10" />
    <dynamics damping="0.01" friction="0" />
  </joint>
  <link name="ear_r">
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
  </link>
  <joint name="ear_pitch_r" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="ear_yaw_r_link" />
    <child link="ear_r" />
    <axis xyz="1 0 0" />
    <limit lower="-0.9" upper="0.8" effort="1" velocity="10" />
    <dynamics damping="0.01" friction="0" />
  </joint>
  <link name="snout_link">
    <inertial>
      <origin xyz="0.02311747851 0 0.000389684813754" rpy="0 -1.52627539445 3.14159265359" />
      <mass value="0.0263139800665" />
      <inertia ixx="1.26984616365e-05" ixy="0" ixz="0" iyy="9.88933553919e-06" iyz="0" izz="6.0373776471e-06" />
    </inertial>
    <visual name="snout">
      <origin xyz="0.02 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0276666666667" />
      </geometry>
      <material name="cream" />
    </visual>
    <visual name="nose">
      <origin xyz="0.052 0 0.004" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.013" />
      </geometry>
      <material name="nose" />
    </visual>
  </link>
  <joint name="snout" type="revolute">
    <origin xyz="0.08 0 0.045" rpy="0 0 0" />
    <parent link="head" />
    <child link="snout_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.25" upper="0.25" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="lip_upper_l_link">
    <inertial>
      <origin xyz="0.007 -0.006 0" rpy="-1.57079632679 -0.862170054667 0.862170054667" />
      <mass value="0.000358479682042" />
      <inertia ixx="1.8565705529e-08" ixy="0" ixz="0" iyy="1.8565705529e-08" iyz="0" izz="2.73915782125e-09" />
    </inertial>
    <visual name="lip_upper_l">
      <origin xyz="0.007 -0.006 0" rpy="-1.57079632679 -0.862170054667 0.862170054667" />
      <geometry>
        <cylinder radius="0.004" length="0.0184390889146" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_l">
      <origin xyz="0.014 -0.012 0" rpy="-1.57079632679 -0.862170054667 0.862170054667" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_l">
      <origin xyz="0 0 0" rpy="-1.57079632679 -0.862170054667 0.862170054667" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_upper_l" type="revolute">
    <origin xyz="0.09 0.02 0.022" rpy="0 0 0" />
    <parent link="head" />
    <child link="lip_upper_l_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="lip_upper_c_link">
    <inertial>
      <origin xyz="0.006 0 0" rpy="-1.57079632679 -0.643501108793 0.643501108793" />
      <mass value="0.000382017666677" />
      <inertia ixx="2.2229406962e-08" ixy="0" ixz="0" iyy="2.2229406962e-08" iyz="0" izz="2.92746169832e-09" />
    </inertial>
    <visual name="lip_upper_c">
      <origin xyz="0.006 0 0" rpy="-1.57079632679 -0.643501108793 0.643501108793" />
      <geometry>
        <cylinder radius="0.004" length="0.02" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_c">
      <origin xyz="0.012 -0.008 0" rpy="-1.57079632679 -0.643501108793 0.643501108793" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_c">
      <origin xyz="0 0.008 0" rpy="-1.57079632679 -0.643501108793 0.643501108793" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_upper_c" type="revolute">
    <origin xyz="0.1 0 0.022" rpy="0 0 0" />
    <parent link="head" />
    <child link="lip_upper_c_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="lip_upper_r_link">
    <inertial>
      <origin xyz="0.007 0.006 0" rpy="1.57079632679 -0.862170054667 -0.862170054667" />
      <mass value="0.000358479682042" />
      <inertia ixx="1.8565705529e-08" ixy="0" ixz="0" iyy="1.8565705529e-08" iyz="0" izz="2.73915782125e-09" />
    </inertial>
    <visual name="lip_upper_r">
      <origin xyz="0.007 0.006 0" rpy="1.57079632679 -0.862170054667 -0.862170054667" />
      <geometry>
        <cylinder radius="0.004" length="0.0184390889146" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_r">
      <origin xyz="0.014 0.012 0" rpy="1.57079632679 -0.862170054667 -0.862170054667" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_upper_r">
      <origin xyz="0 0 0" rpy="1.57079632679 -0.862170054667 -0.862170054667" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_upper_r" type="revolute">
    <origin xyz="0.09 -0.02 0.022" rpy="0 0 0" />
    <parent link="head" />
    <child link="lip_upper_r_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="corner_raise_l_link">
    <inertial>
      <origin xyz="0 0.004 0" rpy="0 0 0" />
      <mass value="8.04247719319e-05" />
      <inertia ixx="5.14718540364e-10" ixy="0" ixz="0" iyy="5.14718540364e-10" iyz="0" izz="5.14718540364e-10" />
    </inertial>
    <visual name="corner_raise_l">
      <origin xyz="0 0.004 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="corner_raise_l" type="revolute">
    <origin xyz="0.085 0.03 0.015" rpy="0 0 0" />
    <parent link="head" />
    <child link="corner_raise_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.35" upper="0.35" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="corner_l">
    <inertial>
      <origin xyz="0.006 -0.001 0" rpy="-1.57079632679 -0.876058050598 0.876058050598" />
      <mass value="0.000315976352775" />
      <inertia ixx="1.30367974088e-08" ixy="0" ixz="0" iyy="1.30367974088e-08" iyz="0" izz="2.39913118711e-09" />
    </inertial>
    <visual name="corner_l">
      <origin xyz="0.006 -0.001 0" rpy="-1.57079632679 -0.876058050598 0.876058050598" />
      <geometry>
        <cylinder radius="0.004" length="0.0156204993518" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="corner_l">
      <origin xyz="0.012 -0.006 0" rpy="-1.57079632679 -0.876058050598 0.876058050598" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="corner_l">
      <origin xyz="0 0.004 0" rpy="-1.57079632679 -0.876058050598 0.876058050598" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="corner_pull_l" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="corner_raise_l_link" />
    <child link="corner_l" />
    <axis xyz="0 0 1" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="corner_raise_r_link">
    <inertial>
      <origin xyz="0 -0.004 0" rpy="0 0 0" />
      <mass value="8.04247719319e-05" />
      <inertia ixx="5.14718540364e-10" ixy="0" ixz="0" iyy="5.14718540364e-10" iyz="0" izz="5.14718540364e-10" />
    </inertial>
    <visual name="corner_raise_r">
      <origin xyz="0 -0.004 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="corner_raise_r" type="revolute">
    <origin xyz="0.085 -0.03 0.015" rpy="0 0 0" />
    <parent link="head" />
    <child link="corner_raise_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.35" upper="0.35" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="corner_r">
    <inertial>
      <origin xyz="0.006 0.001 0" rpy="1.57079632679 -0.876058050598 -0.876058050598" />
      <mass value="0.000315976352775" />
      <inertia ixx="1.30367974088e-08" ixy="0" ixz="0" iyy="1.30367974088e-08" iyz="0" izz="2.39913118711e-09" />
    </inertial>
    <visual name="corner_r">
      <origin xyz="0.006 0.001 0" rpy="1.57079632679 -0.876058050598 -0.876058050598" />
      <geometry>
        <cylinder radius="0.004" length="0.0156204993518" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="corner_r">
      <origin xyz="0.012 0.006 0" rpy="1.57079632679 -0.876058050598 -0.876058050598" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="corner_r">
      <origin xyz="0 -0.004 0" rpy="1.57079632679 -0.876058050598 -0.876058050598" />
      <geometry>
        <sphere radius="0.004" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="corner_pull_r" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="corner_raise_r_link" />
    <child link="corner_r" />
    <axis xyz="0 0 -1" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="jaw_link">
    <inertial>
      <origin xyz="0.0355091649695 0 -0.0049816700611" rpy="0 -1.55710397755 3.14159265359" />
      <mass value="0.0308504398583" />
      <inertia ixx="1.87272509373e-05" ixy="0" ixz="0" iyy="1.30693863318e-05" iyz="0" izz="8.42212534931e-06" />
    </inertial>
    <visual name="jaw">
      <origin xyz="0.035 0 -0.006" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0313333333333" />
      </geometry>
      <material name="cream" />
    </visual>
    <visual name="tongue">
      <origin xyz="0.04 0 0.004" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.0166666666667" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="jaw" type="revolute">
    <origin xyz="0.04 0 0.012" rpy="0 0 0" />
    <parent link="head" />
    <child link="jaw_link" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="0.45" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="lip_lower_l_link">
    <inertial>
      <origin xyz="0.006 -0.005 0" rpy="-1.57079632679 -0.876058050598 0.876058050598" />
      <mass value="0.000234222493092" />
      <inertia ixx="8.87449134655e-09" ixy="0" ixz="0" iyy="8.87449134655e-09" iyz="0" izz="1.36861183553e-09" />
    </inertial>
    <visual name="lip_lower_l">
      <origin xyz="0.006 -0.005 0" rpy="-1.57079632679 -0.876058050598 0.876058050598" />
      <geometry>
        <cylinder radius="0.0035" length="0.0156204993518" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_l">
      <origin xyz="0.012 -0.01 0" rpy="-1.57079632679 -0.876058050598 0.876058050598" />
      <geometry>
        <sphere radius="0.0035" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_l">
      <origin xyz="0 0 0" rpy="-1.57079632679 -0.876058050598 0.876058050598" />
      <geometry>
        <sphere radius="0.0035" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_lower_l" type="revolute">
    <origin xyz="0.058 0.018 0.002" rpy="0 0 0" />
    <parent link="jaw_link" />
    <child link="lip_lower_l_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="lip_lower_c_link">
    <inertial>
      <origin xyz="0.005 0 0" rpy="-1.57079632679 -0.620249485983 0.620249485983" />
      <mass value="0.0002525120777" />
      <inertia ixx="1.09755795169e-08" ixy="0" ixz="0" iyy="1.09755795169e-08" iyz="0" izz="1.48063554125e-09" />
    </inertial>
    <visual name="lip_lower_c">
      <origin xyz="0.005 0 0" rpy="-1.57079632679 -0.620249485983 0.620249485983" />
      <geometry>
        <cylinder radius="0.0035" length="0.0172046505341" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_c">
      <origin xyz="0.01 -0.007 0" rpy="-1.57079632679 -0.620249485983 0.620249485983" />
      <geometry>
        <sphere radius="0.0035" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_c">
      <origin xyz="0 0.007 0" rpy="-1.57079632679 -0.620249485983 0.620249485983" />
      <geometry>
        <sphere radius="0.0035" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_lower_c" type="revolute">
    <origin xyz="0.068 0 0.002" rpy="0 0 0" />
    <parent link="jaw_link" />
    <child link="lip_lower_c_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
  </joint>
  <link name="lip_lower_r_link">
    <inertial>
      <origin xyz="0.006 0.005 0" rpy="1.57079632679 -0.876058050598 -0.876058050598" />
      <mass value="0.000234222493092" />
      <inertia ixx="8.87449134655e-09" ixy="0" ixz="0" iyy="8.87449134655e-09" iyz="0" izz="1.36861183553e-09" />
    </inertial>
    <visual name="lip_lower_r">
      <origin xyz="0.006 0.005 0" rpy="1.57079632679 -0.876058050598 -0.876058050598" />
      <geometry>
        <cylinder radius="0.0035" length="0.0156204993518" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_r">
      <origin xyz="0.012 0.01 0" rpy="1.57079632679 -0.876058050598 -0.876058050598" />
      <geometry>
        <sphere radius="0.0035" />
      </geometry>
      <material name="lip" />
    </visual>
    <visual name="lip_lower_r">
      <origin xyz="0 0 0" rpy="1.57079632679 -0.876058050598 -0.876058050598" />
      <geometry>
        <sphere radius="0.0035" />
      </geometry>
      <material name="lip" />
    </visual>
  </link>
  <joint name="lip_lower_r" type="revolute">
    <origin xyz="0.058 -0.018 0.002" rpy="0 0 0" />
    <parent link="jaw_link" />
    <child link="lip_lower_r_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.3" upper="0.3" effort="0.3" velocity="10" />
    <dynamics damping="0.002" friction="0" />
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
    <parent link="chest" />
    <child link="shoulder_pitch_l_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-1" upper="2.6" effort="15" velocity="10" />
    <dynamics damping="0.3" friction="0" />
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
    <limit lower="-0.3" upper="1.6" effort="15" velocity="10" />
    <dynamics damping="0.3" friction="0" />
  </joint>
  <link name="upper_arm_l">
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
    <child link="upper_arm_l" />
    <axis xyz="0 0 1" />
    <limit lower="-1.2" upper="1.2" effort="15" velocity="10" />
    <dynamics damping="0.3" friction="0" />
  </joint>
  <link name="forearm_l">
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
    <parent link="upper_arm_l" />
    <child link="forearm_l" />
    <axis xyz="0 -1 0" />
    <limit lower="0" upper="2.3" effort="8" velocity="10" />
    <dynamics damping="0.2" friction="0" />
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
    <parent link="forearm_l" />
    <child link="forearm_roll_l_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.5" upper="1.5" effort="3" velocity="10" />
    <dynamics damping="0.05" friction="0" />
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
    <limit lower="-1" upper="1" effort="3" velocity="10" />
    <dynamics damping="0.05" friction="0" />
  </joint>
  <link name="hand_l">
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
    <child link="hand_l" />
    <axis xyz="-1 0 0" />
    <limit lower="-0.6" upper="0.6" effort="3" velocity="10" />
    <dynamics damping="0.05" friction="0" />
  </joint>
  <link name="palm_l" />
  <joint name="hand_l_to_palm_l" type="fixed">
    <origin xyz="0 -0.011 -0.03" rpy="0 1.57079632679 0" />
    <parent link="hand_l" />
    <child link="palm_l" />
  </joint>
  <link name="thumb_l_link">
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
    <parent link="hand_l" />
    <child link="thumb_l_link" />
    <axis xyz="0 0 -1" />
    <limit lower="0" upper="1.2" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="thumb_tip_l_link">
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
    <parent link="thumb_l_link" />
    <child link="thumb_tip_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="index_l_link">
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
    <parent link="hand_l" />
    <child link="index_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="index_tip_l_link">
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
    <parent link="index_l_link" />
    <child link="index_tip_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="index_tip_l" />
  <joint name="index_tip_l_link_to_index_tip_l" type="fixed">
    <origin xyz="0 0 -0.024" rpy="0 1.57079632679 0" />
    <parent link="index_tip_l_link" />
    <child link="index_tip_l" />
  </joint>
  <link name="middle_l_link">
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
    <parent link="hand_l" />
    <child link="middle_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="middle_tip_l_link">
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
    <parent link="middle_l_link" />
    <child link="middle_tip_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="ring_l_link">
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
    <parent link="hand_l" />
    <child link="ring_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="ring_tip_l_link">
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
    <parent link="ring_l_link" />
    <child link="ring_tip_l_link" />
    <axis xyz="-1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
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
    <parent link="chest" />
    <child link="shoulder_pitch_r_link" />
    <axis xyz="0 -1 0" />
    <limit lower="-1" upper="2.6" effort="15" velocity="10" />
    <dynamics damping="0.3" friction="0" />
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
    <limit lower="-0.3" upper="1.6" effort="15" velocity="10" />
    <dynamics damping="0.3" friction="0" />
  </joint>
  <link name="upper_arm_r">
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
    <child link="upper_arm_r" />
    <axis xyz="0 0 -1" />
    <limit lower="-1.2" upper="1.2" effort="15" velocity="10" />
    <dynamics damping="0.3" friction="0" />
  </joint>
  <link name="forearm_r">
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
    <parent link="upper_arm_r" />
    <child link="forearm_r" />
    <axis xyz="0 -1 0" />
    <limit lower="0" upper="2.3" effort="8" velocity="10" />
    <dynamics damping="0.2" friction="0" />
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
    <parent link="forearm_r" />
    <child link="forearm_roll_r_link" />
    <axis xyz="0 0 -1" />
    <limit lower="-1.5" upper="1.5" effort="3" velocity="10" />
    <dynamics damping="0.05" friction="0" />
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
    <limit lower="-1" upper="1" effort="3" velocity="10" />
    <dynamics damping="0.05" friction="0" />
  </joint>
  <link name="hand_r">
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
    <child link="hand_r" />
    <axis xyz="1 0 0" />
    <limit lower="-0.6" upper="0.6" effort="3" velocity="10" />
    <dynamics damping="0.05" friction="0" />
  </joint>
  <link name="palm_r" />
  <joint name="hand_r_to_palm_r" type="fixed">
    <origin xyz="0 0.011 -0.03" rpy="0 1.57079632679 0" />
    <parent link="hand_r" />
    <child link="palm_r" />
  </joint>
  <link name="thumb_r_link">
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
    <parent link="hand_r" />
    <child link="thumb_r_link" />
    <axis xyz="0 0 1" />
    <limit lower="0" upper="1.2" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="thumb_tip_r_link">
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
    <parent link="thumb_r_link" />
    <child link="thumb_tip_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="index_r_link">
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
    <parent link="hand_r" />
    <child link="index_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="index_tip_r_link">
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
    <parent link="index_r_link" />
    <child link="index_tip_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="index_tip_r" />
  <joint name="index_tip_r_link_to_index_tip_r" type="fixed">
    <origin xyz="0 0 -0.024" rpy="0 1.57079632679 0" />
    <parent link="index_tip_r_link" />
    <child link="index_tip_r" />
  </joint>
  <link name="middle_r_link">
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
    <parent link="hand_r" />
    <child link="middle_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="middle_tip_r_link">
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
    <parent link="middle_r_link" />
    <child link="middle_tip_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="ring_r_link">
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
    <parent link="hand_r" />
    <child link="ring_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.4" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
  <link name="ring_tip_r_link">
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
    <parent link="ring_r_link" />
    <child link="ring_tip_r_link" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="1.5" effort="0.6" velocity="10" />
    <dynamics damping="0.005" friction="0" />
  </joint>
</robot>

<mujoco model="leo">
  <!-- Leonardo, the MIT Media Lab's 65-DoF social humanoid, built from primitives.

       Frame: z up, Leo faces +x, Leo's left is +y. Every joint is a hinge with a range,
       armature and damping, driven by one torque motor. Axes are mirrored on the right side
       so that equal joint values give a mirror-symmetric pose. Every body with a joint is named
       `<joint>_link` (the fixed root is `base`); the `home` keyframe is where Leo starts. Face
       sites (ear tips, brow tips, lid edges, mouth corners, lip middles, nose tip) are the
       landmarks that expression tests measure; the `face` camera follows the head. Visual
       geoms are group 2 and collide with nothing; collision geoms are group 3 (contype 1,
       conaffinity 3) and touch the world (contype 2) and Leo's own other parts: hands and arms
       meet the chest, the head, the ears and the other arm. As in Menagerie's H1, only
       neighbours are excluded (`<contact>` below): bodies a joint chain links directly and the
       parts of one hand. -->
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.002" integrator="implicitfast"/>

  <default>
    <default class="leo">
      <joint type="hinge" limited="true" damping="0.05" armature="0.0002" frictionloss="0"/>
      <motor ctrllimited="true" forcelimited="true"/>
      <site group="4" size="0.004" rgba="1 0.2 0.2 1"/>
      <default class="visual">
        <geom type="ellipsoid" contype="0" conaffinity="0" group="2" density="300"
          material="fur"/>
      </default>
      <default class="collision">
        <geom contype="1" conaffinity="3" group="3" condim="3" friction="1 0.02 0.001"
          density="0" rgba="0.9 0.4 0.2 0.4" solref="0.004 1"/>
      </default>
      <!-- Joint damping and dry friction of small geared DC motors: frictionloss is 1 % of
           each group's peak torque, the share Menagerie's system-identified Dynamixel models
           show (dynamixel_2r: 0.1 Nm on MX-64/106 servos of 6-8 Nm, 1.2-1.7 %; robotis_op3:
           0.03 Nm on XM430s of ~4 Nm, 0.75 %); viscous damping is 1.5-7 % of the peak torque
           per rad/s (the heavy torso most), as the geared motors' back-EMF gives. -->
      <default class="torso">
        <joint damping="2" frictionloss="0.3" armature="0.05"/>
        <motor ctrlrange="-30 30" forcerange="-30 30"/>
      </default>
      <default class="neck">
        <joint damping="0.3" frictionloss="0.08" armature="0.01"/>
        <motor ctrlrange="-8 8" forcerange="-8 8"/>
      </default>
      <default class="eye">
        <joint damping="0.002" frictionloss="0.003" armature="0.0002"/>
        <motor ctrlrange="-0.3 0.3" forcerange="-0.3 0.3"/>
      </default>
      <default class="lid">
        <joint damping="0.001" frictionloss="0.001" armature="0.0001" range="-0.3 1.1"/>
        <motor ctrlrange="-0.1 0.1" forcerange="-0.1 0.1"/>
      </default>
      <default class="brow">
        <joint damping="0.001" frictionloss="0.001" armature="0.0001" range="-0.5 0.5"/>
        <motor ctrlrange="-0.1 0.1" forcerange="-0.1 0.1"/>
      </default>
      <default class="ear">
        <joint damping="0.01" frictionloss="0.01" armature="0.001"/>
        <motor ctrlrange="-1 1" forcerange="-1 1"/>
      </default>
      <default class="mouth">
        <joint damping="0.002" frictionloss="0.003" armature="0.0002" range="-0.3 0.3"/>
        <motor ctrlrange="-0.3 0.3" forcerange="-0.3 0.3"/>
      </default>
      <default class="shoulder">
        <joint damping="0.3" frictionloss="0.15" armature="0.02"/>
        <motor ctrlrange="-15 15" forcerange="-15 15"/>
      </default>
      <default class="elbow">
        <joint damping="0.2" frictionloss="0.08" armature="0.01"/>
        <motor ctrlrange="-8 8" forcerange="-8 8"/>
      </default>
      <default class="wrist">
        <joint damping="0.05" frictionloss="0.03" armature="0.003"/>
        <motor ctrlrange="-3 3" forcerange="-3 3"/>
      </default>
      <default class="finger">
        <joint damping="0.005" frictionloss="0.006" armature="0.0003" range="0 1.4"/>
        <motor ctrlrange="-0.6 0.6" forcerange="-0.6 0.6"/>
      </default>
    </default>
  </default>

  <asset>
    <texture name="fur" type="2d" builtin="flat" mark="random" random="0.35" width="256"
      height="256" rgb1="0.50 0.34 0.20" markrgb="0.66 0.49 0.30"/>
    <texture name="cream_fur" type="2d" builtin="flat" mark="random" random="0.3" width="256"
      height="256" rgb1="0.86 0.74 0.57" markrgb="0.95 0.86 0.70"/>
    <material name="fur" texture="fur" texrepeat="3 3" specular="0.05" shininess="0.05"/>
    <material name="cream" texture="cream_fur" texrepeat="3 3" specular="0.05"/>
    <material name="dark_fur" rgba="0.30 0.19 0.10 1" specular="0.05"/>
    <material name="ear_inner" rgba="0.86 0.62 0.55 1" specular="0.1"/>
    <material name="sclera" rgba="0.96 0.94 0.90 1" specular="0.5" shininess="0.6"/>
    <material name="iris" rgba="0.42 0.24 0.09 1" specular="0.6" shininess="0.8"/>
    <material name="pupil" rgba="0.03 0.02 0.02 1" specular="0.9" shininess="0.9"/>
    <material name="nose" rgba="0.12 0.08 0.07 1" specular="0.6" shininess="0.7"/>
    <material name="lip" rgba="0.45 0.22 0.20 1" specular="0.2"/>
    <material name="skin" rgba="0.72 0.55 0.43 1" specular="0.1"/>
  </asset>

  <worldbody>
    <body name="base" childclass="leo" pos="0 0 0.6">
      <geom class="visual" name="pelvis" size="0.085 0.105 0.065" pos="0 0 0.03"/>
      <geom class="visual" name="thigh_l" type="capsule" size="0.035" fromto="0 0.05 0.0 0.11 0.06 -0.01"/>
      <geom class="visual" name="thigh_r" type="capsule" size="0.035" fromto="0 -0.05 0.0 0.11 -0.06 -0.01"/>
      <geom class="visual" name="shin_l" type="capsule" size="0.03" fromto="0.11 0.06 -0.01 0.12 0.065 -0.14"/>
      <geom class="visual" name="shin_r" type="capsule" size="0.03" fromto="0.11 -0.06 -0.01 0.12 -0.065 -0.14"/>
      <geom class="visual" name="foot_l" size="0.05 0.03 0.02" pos="0.15 0.065 -0.165" material="dark_fur"/>
      <geom class="visual" name="foot_r" size="0.05 0.03 0.02" pos="0.15 -0.065 -0.165" material="dark_fur"/>
      <body name="torso_yaw_link" pos="0 0 0.06">
        <inertial pos="0 0 0.02" mass="0.3" diaginertia="0.0006 0.0006 0.0006"/>
        <joint name="torso_yaw" class="torso" axis="0 0 1" range="-0.6 0.6"/>
        <geom class="visual" name="waist" size="0.075 0.095 0.04" pos="0 0 0.01"/>
        <body name="torso_pitch_link">
          <inertial pos="0 0 0.03" mass="0.3" diaginertia="0.0006 0.0006 0.0006"/>
          <joint name="torso_pitch" class="torso" axis="0 1 0" range="-0.3 0.5"/>
          <geom class="visual" name="lower_back" size="0.07 0.09 0.05" pos="-0.01 0 0.04"/>
          <body name="torso_roll_link">
            <joint name="torso_roll" class="torso" axis="1 0 0" range="-0.3 0.3"/>
            <geom class="visual" name="chest" size="0.085 0.1 0.13" pos="0 0 0.12"/>
            <geom class="visual" name="belly" size="0.05 0.075 0.09" pos="0.04 0 0.1"
              material="cream"/>
            <geom class="collision" name="chest_collision" type="capsule" size="0.08 0.07"
              pos="0 0 0.12"/>
            <!-- Neck and head. -->
            <body name="neck_yaw_link" pos="0 0 0.235">
              <inertial pos="0 0 0.01" mass="0.08" diaginertia="0.00006 0.00006 0.00006"/>
              <joint name="neck_yaw" class="neck" axis="0 0 1" range="-1.2 1.2"/>
              <geom class="visual" name="neck_ruff" size="0.05 0.055 0.02" pos="0 0 0.01"/>
              <body name="neck_pitch_link">
                <inertial pos="0 0 0.02" mass="0.08" diaginertia="0.00006 0.00006 0.00006"/>
                <joint name="neck_pitch" class="neck" axis="0 1 0" range="-0.5 0.6"/>
                <geom class="visual" name="neck" type="capsule" size="0.035 0.02" pos="0 0 0.03"/>
                <body name="neck_roll_link" pos="0 0 0.05">
                  <inertial pos="0 0 0.005" mass="0.05" diaginertia="0.00003 0.00003 0.00003"/>
                  <joint name="neck_roll" class="neck" axis="1 0 0" range="-0.4 0.4"/>
                  <geom class="visual" name="neck_top" size="0.036 0.04 0.015" pos="0 0 0.01"/>
                  <body name="head_pitch_link" pos="0 0 0.02">
                    <joint name="head_pitch" class="neck" axis="0 1 0" range="-0.5 0.5"/>
                    <geom class="visual" name="skull" size="0.075 0.08 0.072" pos="0.005 0 0.065"/>
                    <geom class="visual" name="cheek_l" size="0.04 0.035 0.035" pos="0.045 0.045 0.035" material="cream"/>
                    <geom class="visual" name="cheek_r" size="0.04 0.035 0.035" pos="0.045 -0.045 0.035" material="cream"/>
                    <geom class="visual" name="forehead_tuft" size="0.03 0.04 0.018" pos="0.04 0 0.125"/>
                    <geom class="visual" name="muzzle" size="0.042 0.044 0.026" pos="0.075 0 0.032" material="cream"/>
                    <geom class="collision" name="head_collision" type="sphere" size="0.08" pos="0.01 0 0.06"/>
                    <site name="head_gaze" pos="0.07 0 0.07"/>
                    <!-- Eyes: pan then tilt; the gaze site's x axis is the line of sight. -->
                    <body name="eye_pan_l_link" pos="0.07 0.033 0.07">
                      <inertial pos="0 0 0" mass="0.004" diaginertia="4e-7 4e-7 4e-7"/>
                      <joint name="eye_pan_l" class="eye" axis="0 0 1" range="-0.7 0.7"/>
                      <body name="eye_tilt_l_link">
                        <joint name="eye_tilt_l" class="eye" axis="0 1 0" range="-0.6 0.6"/>
                        <geom class="visual" name="sclera_l" type="sphere" size="0.018" material="sclera"/>
                        <geom class="visual" name="iris_l" size="0.003 0.0105 0.0105" pos="0.0158 0 0" material="iris"/>
                        <geom class="visual" name="pupil_l" size="0.0015 0.005 0.005" pos="0.0186 0 0" material="pupil"/>
                        <site name="gaze_l" pos="0 0 0"/>
                        <!-- What Leo sees: along the left eye's line of sight, clear of the snout. -->
                        <camera name="leo_eye" pos="0.06 0 0" xyaxes="0 -1 0 0 0 1" fovy="60"/>
                      </body>
                    </body>
                    <body name="eye_pan_r_link" pos="0.07 -0.033 0.07">
                      <inertial pos="0 0 0" mass="0.004" diaginertia="4e-7 4e-7 4e-7"/>
                      <joint name="eye_pan_r" class="eye" axis="0 0 1" range="-0.7 0.7"/>
                      <body name="eye_tilt_r_link">
                        <joint name="eye_tilt_r" class="eye" axis="0 1 0" range="-0.6 0.6"/>
                        <geom class="visual" name="sclera_r" type="sphere" size="0.018" material="sclera"/>
                        <geom class="visual" name="iris_r" size="0.003 0.0105 0.0105" pos="0.0158 0 0" material="iris"/>
                        <geom class="visual" name="pupil_r" size="0.0015 0.005 0.005" pos="0.0186 0 0" material="pupil"/>
                        <site name="gaze_r" pos="0 0 0"/>
                      </body>
                    </body>
                    <!-- Eyelids: shells hinged at the eye centre; positive closes. The edge sites
                         mark where upper and lower lids meet when closed. -->
                    <body name="lid_upper_l_link" pos="0.07 0.033 0.07">
                      <joint name="lid_upper_l" class="lid" axis="0 1 0"/>
                      <geom class="visual" name="lid_upper_l" size="0.012 0.021 0.007" pos="0.004 0 0.0175"/>
                      <site name="lid_upper_edge_l" pos="0.014 0 0.013"/>
                    </body>
                    <body name="lid_lower_l_link" pos="0.07 0.033 0.07">
                      <joint name="lid_lower_l" class="lid" axis="0 -1 0" range="-0.3 0.8"/>
                      <geom class="visual" name="lid_lower_l" size="0.011 0.02 0.006" pos="0.004 0 -0.0175" material="cream"/>
                      <site name="lid_lower_edge_l" pos="0.013 0 -0.013"/>
                    </body>
                    <body name="lid_upper_r_link" pos="0.07 -0.033 0.07">
                      <joint name="lid_upper_r" class="lid" axis="0 1 0"/>
                      <geom class="visual" name="lid_upper_r" size="0.012 0.021 0.007" pos="0.004 0 0.0175"/>
                      <site name="lid_upper_edge_r" pos="0.014 0 0.013"/>
                    </body>
                    <body name="lid_lower_r_link" pos="0.07 -0.033 0.07">
                      <joint name="lid_lower_r" class="lid" axis="0 -1 0" range="-0.3 0.8"/>
                      <geom class="visual" name="lid_lower_r" size="0.011 0.02 0.006" pos="0.004 0 -0.0175" material="cream"/>
                      <site name="lid_lower_edge_r" pos="0.013 0 -0.013"/>
                    </body>
                    <!-- Brows: two segments per side, hinged at the brow's middle; positive raises
                         the segment's free end (its site). -->
                    <body name="brow_inner_l_link" pos="0.082 0.033 0.097">
                      <joint name="brow_inner_l" class="brow" axis="-1 0 0"/>
                      <geom class="visual" name="brow_inner_l" type="capsule" size="0.004" fromto="0 0 0 0 -0.022 0" material="dark_fur"/>
                      <site name="brow_inner_tip_l" pos="0 -0.022 0"/>
                    </body>
                    <body name="brow_outer_l_link" pos="0.082 0.033 0.097">
                      <joint name="brow_outer_l" class="brow" axis="1 0 0"/>
                      <geom class="visual" name="brow_outer_l" type="capsule" size="0.004" fromto="0 0 0 -0.005 0.022 0" material="dark_fur"/>
                      <site name="brow_outer_tip_l" pos="-0.005 0.022 0"/>
                    </body>
                    <body name="brow_inner_r_link" pos="0.082 -0.033 0.097">
                      <joint name="brow_inner_r" class="brow" axis="1 0 0"/>
                      <geom class="visual" name="brow_inner_r" type="capsule" size="0.004" fromto="0 0 0 0 0.022 0" material="dark_fur"/>
                      <site name="brow_inner_tip_r" pos="0 0.022 0"/>
                    </body>
                    <body name="brow_outer_r_link" pos="0.082 -0.033 0.097">
                      <joint name="brow_outer_r" class="brow" axis="-1 0 0"/>
                      <geom class="visual" name="brow_outer_r" type="capsule" size="0.004" fromto="0 0 0 -0.005 -0.022 0" material="dark_fur"/>
                      <site name="brow_outer_tip_r" pos="-0.005 -0.022 0"/>
                    </body>
                    <!-- Ears: very large. Positive yaw swings the tip forward, positive pitch
                         raises it (perk); negative values turn it back and down (droop). -->
                    <body name="ear_yaw_l_link" pos="-0.01 0.065 0.115">
                      <inertial pos="0 0 0" mass="0.01" diaginertia="2e-6 2e-6 2e-6"/>
                      <joint name="ear_yaw_l" class="ear" axis="0 0 -1" range="-0.6 0.6"/>
                      <body name="ear_pitch_l_link">
                        <joint name="ear_pitch_l" class="ear" axis="1 0 0" range="-0.9 0.8"/>
                        <geom class="visual" name="ear_l" size="0.016 0.1 0.04" pos="0 0.095 -0.005"/>
                        <geom class="visual" name="ear_inner_l" size="0.006 0.085 0.03" pos="0.011 0.095 -0.005" material="ear_inner"/>
                        <geom class="collision" name="ear_l_collision" type="capsule" size="0.03" fromto="0 0.03 -0.005 0 0.165 -0.005"/>
                        <site name="ear_tip_l" pos="0 0.19 -0.005"/>
                      </body>
                    </body>
                    <body name="ear_yaw_r_link" pos="-0.01 -0.065 0.115">
                      <inertial pos="0 0 0" mass="0.01" diaginertia="2e-6 2e-6 2e-6"/>
                      <joint name="ear_yaw_r" class="ear" axis="0 0 1" range="-0.6 0.6"/>
                      <body name="ear_pitch_r_link">
                        <joint name="ear_pitch_r" class="ear" axis="-1 0 0" range="-0.9 0.8"/>
                        <geom class="visual" name="ear_r" size="0.016 0.1 0.04" pos="0 -0.095 -0.005"/>
                        <geom class="visual" name="ear_inner_r" size="0.006 0.085 0.03" pos="0.011 -0.095 -0.005" material="ear_inner"/>
                        <geom class="collision" name="ear_r_collision" type="capsule" size="0.03" fromto="0 -0.03 -0.005 0 -0.165 -0.005"/>
                        <site name="ear_tip_r" pos="0 -0.19 -0.005"/>
                      </body>
                    </body>
                    <!-- Snout: the nose pad wrinkles up (positive). -->
                    <body name="snout_link" pos="0.08 0 0.045">
                      <joint name="snout" class="mouth" axis="0 -1 0" range="-0.25 0.25"/>
                      <geom class="visual" name="snout" size="0.035 0.03 0.018" pos="0.02 0 0.003" material="cream"/>
                      <geom class="visual" name="nose" size="0.012 0.017 0.01" pos="0.052 0 0.006" material="nose"/>
                      <site name="nose_tip" pos="0.064 0 0.006"/>
                    </body>
                    <!-- Upper lips along the muzzle's lower rim. The centre one is hinged well
                         behind it so that it moves several millimetres (positive lifts); a side
                         one turns about its mouth corner's raise axis (positive raises its
                         outer end), so that with equal angles side lip and corner move as one
                         piece and the mouth stays one line, curved up (a smile) or down. -->
                    <body name="lip_upper_l_link" pos="0.07 0.02 0.035">
                      <joint name="lip_upper_l" class="mouth" axis="1 0 0" pos="0 -0.014 -0.023"/>
                      <geom class="visual" name="lip_upper_l" type="capsule" size="0.0045" fromto="0.031 -0.009 -0.022 0.019 0.011 -0.02" material="lip"/>
                    </body>
                    <body name="lip_upper_c_link" pos="0.075 0 0.035">
                      <joint name="lip_upper_c" class="mouth" axis="0 -1 0"/>
                      <geom class="visual" name="lip_upper_c" type="capsule" size="0.005" fromto="0.029 -0.011 -0.022 0.029 0.011 -0.022" material="lip"/>
                      <site name="lip_upper_mid" pos="0.034 0 -0.022"/>
                    </body>
                    <body name="lip_upper_r_link" pos="0.07 -0.02 0.035">
                      <joint name="lip_upper_r" class="mouth" axis="-1 0 0" pos="0 0.014 -0.023"/>
                      <geom class="visual" name="lip_upper_r" type="capsule" size="0.0045" fromto="0.031 0.009 -0.022 0.019 -0.011 -0.02" material="lip"/>
                    </body>
                    <!-- Mouth corners: raise (positive: up, a smile) about a hinge 3 cm inboard,
                         then pull (positive: back and out) about a hinge behind and inboard. -->
                    <body name="corner_raise_l_link" pos="0.086 0.036 0.012">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-8 1e-8 1e-8"/>
                      <joint name="corner_raise_l" class="mouth" axis="1 0 0" pos="0 -0.03 0" range="-0.35 0.35"/>
                      <body name="corner_pull_l_link">
                        <joint name="corner_pull_l" class="mouth" axis="0 0 1" pos="-0.02 -0.02 0"/>
                        <geom class="visual" name="corner_l" type="capsule" size="0.0045" fromto="0 0 0 0.012 -0.01 0.001" material="lip"/>
                        <site name="mouth_corner_l" pos="0 0 0"/>
                      </body>
                    </body>
                    <body name="corner_raise_r_link" pos="0.086 -0.036 0.012">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-8 1e-8 1e-8"/>
                      <joint name="corner_raise_r" class="mouth" axis="-1 0 0" pos="0 0.03 0" range="-0.35 0.35"/>
                      <body name="corner_pull_r_link">
                        <joint name="corner_pull_r" class="mouth" axis="0 0 -1" pos="-0.02 0.02 0"/>
                        <geom class="visual" name="corner_r" type="capsule" size="0.0045" fromto="0 0 0 0.012 0.01 0.001" material="lip"/>
                        <site name="mouth_corner_r" pos="0 0 0"/>
                      </body>
                    </body>
                    <!-- Jaw (positive opens) with the lower lips, hinged like the upper ones
                         (the side ones about the corners' raise axes while the jaw is shut);
                         positive lowers (a pout; a side lip's outer end). -->
                    <body name="jaw_link" pos="0.035 0 0.012">
                      <joint name="jaw" class="mouth" axis="0 1 0" range="-0.05 0.45"/>
                      <geom class="visual" name="jaw" size="0.042 0.034 0.013" pos="0.04 0 -0.012" material="cream"/>
                      <geom class="visual" name="tongue" size="0.025 0.02 0.005" pos="0.045 0 -0.002" material="lip"/>
                      <body name="lip_lower_l_link" pos="0.04 0.02 -0.01">
                        <joint name="lip_lower_l" class="mouth" axis="-1 0 0" pos="0.011 -0.014 0.01"/>
                        <geom class="visual" name="lip_lower_l" type="capsule" size="0.004" fromto="0.031 -0.009 0.008 0.019 0.011 0.009" material="lip"/>
                      </body>
                      <body name="lip_lower_c_link" pos="0.045 0 -0.01">
                        <joint name="lip_lower_c" class="mouth" axis="0 1 0"/>
                        <geom class="visual" name="lip_lower_c" type="capsule" size="0.0045" fromto="0.029 -0.01 0.008 0.029 0.01 0.008" material="lip"/>
                        <site name="lip_lower_mid" pos="0.034 0 0.006"/>
                      </body>
                      <body name="lip_lower_r_link" pos="0.04 -0.02 -0.01">
                        <joint name="lip_lower_r" class="mouth" axis="1 0 0" pos="0.011 0.014 0.01"/>
                        <geom class="visual" name="lip_lower_r" type="capsule" size="0.004" fromto="0.031 0.009 0.008 0.019 -0.011 0.009" material="lip"/>
                      </body>
                    </body>
                    <!-- A close-up of the face from the front, following the head. -->
                    <camera name="face" pos="0.62 0 0.09" xyaxes="0 1 0 0 0 1" fovy="34"/>
                  </body>
                </body>
              </body>
            </body>
            <!-- Left arm. Positive shoulder pitch and elbow raise the arm forward. -->
            <body name="shoulder_pitch_l_link" pos="0 0.115 0.2">
              <inertial pos="0 0 0" mass="0.1" diaginertia="0.00005 0.00005 0.00005"/>
              <joint name="shoulder_pitch_l" class="shoulder" axis="0 -1 0" range="-1.0 2.6"/>
              <geom class="visual" name="shoulder_l" type="sphere" size="0.04" pos="0 0.01 0"/>
              <body name="shoulder_roll_l_link">
                <inertial pos="0 0 -0.01" mass="0.08" diaginertia="0.00004 0.00004 0.00004"/>
                <joint name="shoulder_roll_l" class="shoulder" axis="1 0 0" range="-0.3 1.6"/>
                <body name="shoulder_yaw_l_link" pos="0 0.015 0">
                  <joint name="shoulder_yaw_l" class="shoulder" axis="0 0 1" range="-1.2 1.2"/>
                  <geom class="visual" name="upper_arm_l" type="capsule" size="0.032" fromto="0 0 -0.01 0 0 -0.12"/>
                  <geom class="visual" name="bicep_l" size="0.028 0.022 0.04" pos="0.012 0 -0.06"/>
                  <geom class="collision" name="upper_arm_l_collision" type="capsule" size="0.03" fromto="0 0 -0.02 0 0 -0.115"/>
                  <body name="elbow_l_link" pos="0 0 -0.13">
                    <joint name="elbow_l" class="elbow" axis="0 -1 0" range="0 2.3"/>
                    <geom class="visual" name="elbow_l" type="sphere" size="0.028"/>
                    <geom class="visual" name="forearm_upper_l" type="capsule" size="0.026" fromto="0 0 -0.01 0 0 -0.06"/>
                    <geom class="collision" name="forearm_l_collision" type="capsule" size="0.025" fromto="0 0 -0.01 0 0 -0.11"/>
                    <body name="forearm_roll_l_link" pos="0 0 -0.06">
                      <joint name="forearm_roll_l" class="wrist" axis="0 0 1" range="-1.5 1.5"/>
                      <geom class="visual" name="forearm_lower_l" type="capsule" size="0.022" fromto="0 0 0 0 0 -0.05"/>
                      <geom class="visual" name="cuff_l" size="0.024 0.02 0.01" pos="0.006 0 -0.03" material="cream"/>
                      <body name="wrist_pitch_l_link" pos="0 0 -0.06">
                        <inertial pos="0 0 -0.005" mass="0.02" diaginertia="4e-6 4e-6 4e-6"/>
                        <joint name="wrist_pitch_l" class="wrist" axis="0 -1 0" range="-1.0 1.0"/>
                        <body name="wrist_yaw_l_link">
                          <joint name="wrist_yaw_l" class="wrist" axis="-1 0 0" range="-0.6 0.6"/>
                          <geom class="visual" name="palm_l" type="box" size="0.022 0.011 0.026" pos="0 0 -0.028" material="skin"/>
                          <geom class="collision" name="palm_l_collision" type="box" size="0.022 0.011 0.026" pos="0 0 -0.028"/>
                          <site name="palm_l" pos="0 -0.011 -0.03" quat="0.7071068 0 0.7071068 0"/>
                          <body name="thumb_abduct_l_link" pos="0.022 -0.004 -0.012">
                            <joint name="thumb_abduct_l" class="finger" axis="0 0 -1" range="0 1.2"/>
                            <geom class="visual" name="thumb_base_l" type="capsule" size="0.0065" fromto="0 0 0 0.012 -0.006 -0.012" material="skin"/>
                            <body name="thumb_flex_l_link" pos="0.012 -0.006 -0.012">
                              <joint name="thumb_flex_l" class="finger" axis="-1 0 0"/>
                              <geom class="visual" name="thumb_tip_l" type="capsule" size="0.006" fromto="0 0 0 0.006 -0.004 -0.016" material="skin"/>
                              <geom class="collision" name="thumb_l_collision" type="capsule" size="0.006" fromto="0 0 0 0.006 -0.004 -0.016"/>
                            </body>
                          </body>
                          <body name="index_flex_l_link" pos="0.014 0 -0.054">
                            <joint name="index_flex_l" class="finger" axis="-1 0 0"/>
                            <geom class="visual" name="index_base_l" type="capsule" size="0.0065" fromto="0 0 0 0 0 -0.024" material="skin"/>
                            <geom class="collision" name="index_base_l_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.024"/>
                            <body name="index_curl_l_link" pos="0 0 -0.024">
                              <joint name="index_curl_l" class="finger" axis="-1 0 0" range="0 1.5"/>
                              <geom class="visual" name="index_tip_l" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.018" material="skin"/>
                              <geom class="collision" name="index_tip_l_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.018"/>
                              <site name="index_tip_l" pos="0 0 -0.024" quat="0.7071068 0 0.7071068 0"/>
                            </body>
                          </body>
                          <body name="middle_flex_l_link" pos="0 0 -0.054">
                            <joint name="middle_flex_l" class="finger" axis="-1 0 0"/>
                            <geom class="visual" name="middle_base_l" type="capsule" size="0.0065" fromto="0 0 0 0 0 -0.02" material="skin"/>
                            <geom class="collision" name="middle_base_l_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.02"/>
                            <body name="middle_curl_l_link" pos="0 0 -0.02">
                              <joint name="middle_curl_l" class="finger" axis="-1 0 0" range="0 1.5"/>
                              <geom class="visual" name="middle_tip_l" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.016" material="skin"/>
                              <geom class="collision" name="middle_tip_l_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.016"/>
                            </body>
                          </body>
                          <body name="ring_flex_l_link" pos="-0.014 0 -0.054">
                            <joint name="ring_flex_l" class="finger" axis="-1 0 0"/>
                            <geom class="visual" name="ring_base_l" type="capsule" size="0.0065" fromto="0 0 0 0 0 -0.018" material="skin"/>
                            <geom class="collision" name="ring_base_l_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.018"/>
                            <body name="ring_curl_l_link" pos="0 0 -0.018">
                              <joint name="ring_curl_l" class="finger" axis="-1 0 0" range="0 1.5"/>
                              <geom class="visual" name="ring_tip_l" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.014" material="skin"/>
                              <geom class="collision" name="ring_tip_l_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.014"/>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
            <!-- Right arm: the mirror of the left. -->
            <body name="shoulder_pitch_r_link" pos="0 -0.115 0.2">
              <inertial pos="0 0 0" mass="0.1" diaginertia="0.00005 0.00005 0.00005"/>
              <joint name="shoulder_pitch_r" class="shoulder" axis="0 -1 0" range="-1.0 2.6"/>
              <geom class="visual" name="shoulder_r" type="sphere" size="0.04" pos="0 -0.01 0"/>
              <body name="shoulder_roll_r_link">
                <inertial pos="0 0 -0.01" mass="0.08" diaginertia="0.00004 0.00004 0.00004"/>
                <joint name="shoulder_roll_r" class="shoulder" axis="-1 0 0" range="-0.3 1.6"/>
                <body name="shoulder_yaw_r_link" pos="0 -0.015 0">
                  <joint name="shoulder_yaw_r" class="shoulder" axis="0 0 -1" range="-1.2 1.2"/>
                  <geom class="visual" name="upper_arm_r" type="capsule" size="0.032" fromto="0 0 -0.01 0 0 -0.12"/>
                  <geom class="visual" name="bicep_r" size="0.028 0.022 0.04" pos="0.012 0 -0.06"/>
                  <geom class="collision" name="upper_arm_r_collision" type="capsule" size="0.03" fromto="0 0 -0.02 0 0 -0.115"/>
                  <body name="elbow_r_link" pos="0 0 -0.13">
                    <joint name="elbow_r" class="elbow" axis="0 -1 0" range="0 2.3"/>
                    <geom class="visual" name="elbow_r" type="sphere" size="0.028"/>
                    <geom class="visual" name="forearm_upper_r" type="capsule" size="0.026" fromto="0 0 -0.01 0 0 -0.06"/>
                    <geom class="collision" name="forearm_r_collision" type="capsule" size="0.025" fromto="0 0 -0.01 0 0 -0.11"/>
                    <body name="forearm_roll_r_link" pos="0 0 -0.06">
                      <joint name="forearm_roll_r" class="wrist" axis="0 0 -1" range="-1.5 1.5"/>
                      <geom class="visual" name="forearm_lower_r" type="capsule" size="0.022" fromto="0 0 0 0 0 -0.05"/>
                      <geom class="visual" name="cuff_r" size="0.024 0.02 0.01" pos="0.006 0 -0.03" material="cream"/>
                      <body name="wrist_pitch_r_link" pos="0 0 -0.06">
                        <inertial pos="0 0 -0.005" mass="0.02" diaginertia="4e-6 4e-6 4e-6"/>
                        <joint name="wrist_pitch_r" class="wrist" axis="0 -1 0" range="-1.0 1.0"/>
                        <body name="wrist_yaw_r_link">
                          <joint name="wrist_yaw_r" class="wrist" axis="1 0 0" range="-0.6 0.6"/>
                          <geom class="visual" name="palm_r" type="box" size="0.022 0.011 0.026" pos="0 0 -0.028" material="skin"/>
                          <geom class="collision" name="palm_r_collision" type="box" size="0.022 0.011 0.026" pos="0 0 -0.028"/>
                          <site name="palm_r" pos="0 0.011 -0.03" quat="0.7071068 0 0.7071068 0"/>
                          <body name="thumb_abduct_r_link" pos="0.022 0.004 -0.012">
                            <joint name="thumb_abduct_r" class="finger" axis="0 0 1" range="0 1.2"/>
                            <geom class="visual" name="thumb_base_r" type="capsule" size="0.0065" fromto="0 0 0 0.012 0.006 -0.012" material="skin"/>
                            <body name="thumb_flex_r_link" pos="0.012 0.006 -0.012">
                              <joint name="thumb_flex_r" class="finger" axis="1 0 0"/>
                              <geom class="visual" name="thumb_tip_r" type="capsule" size="0.006" fromto="0 0 0 0.006 0.004 -0.016" material="skin"/>
                              <geom class="collision" name="thumb_r_collision" type="capsule" size="0.006" fromto="0 0 0 0.006 0.004 -0.016"/>
                            </body>
                          </body>
                          <body name="index_flex_r_link" pos="0.014 0 -0.054">
                            <joint name="index_flex_r" class="finger" axis="1 0 0"/>
                            <geom class="visual" name="index_base_r" type="capsule" size="0.0065" fromto="0 0 0 0 0 -0.024" material="skin"/>
                            <geom class="collision" name="index_base_r_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.024"/>
                            <body name="index_curl_r_link" pos="0 0 -0.024">
                              <joint name="index_curl_r" class="finger" axis="1 0 0" range="0 1.5"/>
                              <geom class="visual" name="index_tip_r" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.018" material="skin"/>
                              <geom class="collision" name="index_tip_r_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.018"/>
                              <site name="index_tip_r" pos="0 0 -0.024" quat="0.7071068 0 0.7071068 0"/>
                            </body>
                          </body>
                          <body name="middle_flex_r_link" pos="0 0 -0.054">
                            <joint name="middle_flex_r" class="finger" axis="1 0 0"/>
                            <geom class="visual" name="middle_base_r" type="capsule" size="0.0065" fromto="0 0 0 0 0 -0.02" material="skin"/>
                            <geom class="collision" name="middle_base_r_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.02"/>
                            <body name="middle_curl_r_link" pos="0 0 -0.02">
                              <joint name="middle_curl_r" class="finger" axis="1 0 0" range="0 1.5"/>
                              <geom class="visual" name="middle_tip_r" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.016" material="skin"/>
                              <geom class="collision" name="middle_tip_r_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.016"/>
                            </body>
                          </body>
                          <body name="ring_flex_r_link" pos="-0.014 0 -0.054">
                            <joint name="ring_flex_r" class="finger" axis="1 0 0"/>
                            <geom class="visual" name="ring_base_r" type="capsule" size="0.0065" fromto="0 0 0 0 0 -0.018" material="skin"/>
                            <geom class="collision" name="ring_base_r_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.018"/>
                            <body name="ring_curl_r_link" pos="0 0 -0.018">
                              <joint name="ring_curl_r" class="finger" axis="1 0 0" range="0 1.5"/>
                              <geom class="visual" name="ring_tip_r" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.014" material="skin"/>
                              <geom class="collision" name="ring_tip_r_collision" type="capsule" size="0.006" fromto="0 0 0 0 0 -0.014"/>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <!-- Neighbours only: the links a joint chain (shoulder, neck, ears, wrist) joins, and
         the parts of each hand. -->
    <exclude body1="torso_roll_link" body2="head_pitch_link"/>
    <exclude body1="head_pitch_link" body2="ear_pitch_l_link"/>
    <exclude body1="head_pitch_link" body2="ear_pitch_r_link"/>
    <exclude body1="torso_roll_link" body2="shoulder_yaw_l_link"/>
    <exclude body1="elbow_l_link" body2="wrist_yaw_l_link"/>
    <exclude body1="elbow_l_link" body2="thumb_flex_l_link"/>
    <exclude body1="wrist_yaw_l_link" body2="thumb_flex_l_link"/>
    <exclude body1="wrist_yaw_l_link" body2="index_curl_l_link"/>
    <exclude body1="wrist_yaw_l_link" body2="middle_curl_l_link"/>
    <exclude body1="wrist_yaw_l_link" body2="ring_curl_l_link"/>
    <exclude body1="thumb_flex_l_link" body2="index_flex_l_link"/>
    <exclude body1="thumb_flex_l_link" body2="index_curl_l_link"/>
    <exclude body1="thumb_flex_l_link" body2="middle_flex_l_link"/>
    <exclude body1="thumb_flex_l_link" body2="middle_curl_l_link"/>
    <exclude body1="thumb_flex_l_link" body2="ring_flex_l_link"/>
    <exclude body1="thumb_flex_l_link" body2="ring_curl_l_link"/>
    <exclude body1="index_flex_l_link" body2="middle_flex_l_link"/>
    <exclude body1="index_flex_l_link" body2="middle_curl_l_link"/>
    <exclude body1="index_flex_l_link" body2="ring_flex_l_link"/>
    <exclude body1="index_flex_l_link" body2="ring_curl_l_link"/>
    <exclude body1="index_curl_l_link" body2="middle_flex_l_link"/>
    <exclude body1="index_curl_l_link" body2="middle_curl_l_link"/>
    <exclude body1="index_curl_l_link" body2="ring_flex_l_link"/>
    <exclude body1="index_curl_l_link" body2="ring_curl_l_link"/>
    <exclude body1="middle_flex_l_link" body2="ring_flex_l_link"/>
    <exclude body1="middle_flex_l_link" body2="ring_curl_l_link"/>
    <exclude body1="middle_curl_l_link" body2="ring_flex_l_link"/>
    <exclude body1="middle_curl_l_link" body2="ring_curl_l_link"/>
    <exclude body1="torso_roll_link" body2="shoulder_yaw_r_link"/>
    <exclude body1="elbow_r_link" body2="wrist_yaw_r_link"/>
    <exclude body1="elbow_r_link" body2="thumb_flex_r_link"/>
    <exclude body1="wrist_yaw_r_link" body2="thumb_flex_r_link"/>
    <exclude body1="wrist_yaw_r_link" body2="index_curl_r_link"/>
    <exclude body1="wrist_yaw_r_link" body2="middle_curl_r_link"/>
    <exclude body1="wrist_yaw_r_link" body2="ring_curl_r_link"/>
    <exclude body1="thumb_flex_r_link" body2="index_flex_r_link"/>
    <exclude body1="thumb_flex_r_link" body2="index_curl_r_link"/>
    <exclude body1="thumb_flex_r_link" body2="middle_flex_r_link"/>
    <exclude body1="thumb_flex_r_link" body2="middle_curl_r_link"/>
    <exclude body1="thumb_flex_r_link" body2="ring_flex_r_link"/>
    <exclude body1="thumb_flex_r_link" body2="ring_curl_r_link"/>
    <exclude body1="index_flex_r_link" body2="middle_flex_r_link"/>
    <exclude body1="index_flex_r_link" body2="middle_curl_r_link"/>
    <exclude body1="index_flex_r_link" body2="ring_flex_r_link"/>
    <exclude body1="index_flex_r_link" body2="ring_curl_r_link"/>
    <exclude body1="index_curl_r_link" body2="middle_flex_r_link"/>
    <exclude body1="index_curl_r_link" body2="middle_curl_r_link"/>
    <exclude body1="index_curl_r_link" body2="ring_flex_r_link"/>
    <exclude body1="index_curl_r_link" body2="ring_curl_r_link"/>
    <exclude body1="middle_flex_r_link" body2="ring_flex_r_link"/>
    <exclude body1="middle_flex_r_link" body2="ring_curl_r_link"/>
    <exclude body1="middle_curl_r_link" body2="ring_flex_r_link"/>
    <exclude body1="middle_curl_r_link" body2="ring_curl_r_link"/>
  </contact>

  <actuator>
    <motor name="torso_yaw" joint="torso_yaw" class="torso"/>
    <motor name="torso_pitch" joint="torso_pitch" class="torso"/>
    <motor name="torso_roll" joint="torso_roll" class="torso"/>
    <motor name="neck_yaw" joint="neck_yaw" class="neck"/>
    <motor name="neck_pitch" joint="neck_pitch" class="neck"/>
    <motor name="neck_roll" joint="neck_roll" class="neck"/>
    <motor name="head_pitch" joint="head_pitch" class="neck"/>
    <motor name="eye_pan_l" joint="eye_pan_l" class="eye"/>
    <motor name="eye_tilt_l" joint="eye_tilt_l" class="eye"/>
    <motor name="eye_pan_r" joint="eye_pan_r" class="eye"/>
    <motor name="eye_tilt_r" joint="eye_tilt_r" class="eye"/>
    <motor name="lid_upper_l" joint="lid_upper_l" class="lid"/>
    <motor name="lid_lower_l" joint="lid_lower_l" class="lid"/>
    <motor name="lid_upper_r" joint="lid_upper_r" class="lid"/>
    <motor name="lid_lower_r" joint="lid_lower_r" class="lid"/>
    <motor name="brow_inner_l" joint="brow_inner_l" class="brow"/>
    <motor name="brow_outer_l" joint="brow_outer_l" class="brow"/>
    <motor name="brow_inner_r" joint="brow_inner_r" class="brow"/>
    <motor name="brow_outer_r" joint="brow_outer_r" class="brow"/>
    <motor name="ear_yaw_l" joint="ear_yaw_l" class="ear"/>
    <motor name="ear_pitch_l" joint="ear_pitch_l" class="ear"/>
    <motor name="ear_yaw_r" joint="ear_yaw_r" class="ear"/>
    <motor name="ear_pitch_r" joint="ear_pitch_r" class="ear"/>
    <motor name="snout" joint="snout" class="mouth"/>
    <motor name="lip_upper_l" joint="lip_upper_l" class="mouth"/>
    <motor name="lip_upper_c" joint="lip_upper_c" class="mouth"/>
    <motor name="lip_upper_r" joint="lip_upper_r" class="mouth"/>
    <motor name="corner_raise_l" joint="corner_raise_l" class="mouth"/>
    <motor name="corner_pull_l" joint="corner_pull_l" class="mouth"/>
    <motor name="corner_raise_r" joint="corner_raise_r" class="mouth"/>
    <motor name="corner_pull_r" joint="corner_pull_r" class="mouth"/>
    <motor name="jaw" joint="jaw" class="mouth"/>
    <motor name="lip_lower_l" joint="lip_lower_l" class="mouth"/>
    <motor name="lip_lower_c" joint="lip_lower_c" class="mouth"/>
    <motor name="lip_lower_r" joint="lip_lower_r" class="mouth"/>
    <motor name="shoulder_pitch_l" joint="shoulder_pitch_l" class="shoulder"/>
    <motor name="shoulder_roll_l" joint="shoulder_roll_l" class="shoulder"/>
    <motor name="shoulder_yaw_l" joint="shoulder_yaw_l" class="shoulder"/>
    <motor name="elbow_l" joint="elbow_l" class="elbow"/>
    <motor name="forearm_roll_l" joint="forearm_roll_l" class="wrist"/>
    <motor name="wrist_pitch_l" joint="wrist_pitch_l" class="wrist"/>
    <motor name="wrist_yaw_l" joint="wrist_yaw_l" class="wrist"/>
    <motor name="thumb_abduct_l" joint="thumb_abduct_l" class="finger"/>
    <motor name="thumb_flex_l" joint="thumb_flex_l" class="finger"/>
    <motor name="index_flex_l" joint="index_flex_l" class="finger"/>
    <motor name="index_curl_l" joint="index_curl_l" class="finger"/>
    <motor name="middle_flex_l" joint="middle_flex_l" class="finger"/>
    <motor name="middle_curl_l" joint="middle_curl_l" class="finger"/>
    <motor name="ring_flex_l" joint="ring_flex_l" class="finger"/>
    <motor name="ring_curl_l" joint="ring_curl_l" class="finger"/>
    <motor name="shoulder_pitch_r" joint="shoulder_pitch_r" class="shoulder"/>
    <motor name="shoulder_roll_r" joint="shoulder_roll_r" class="shoulder"/>
    <motor name="shoulder_yaw_r" joint="shoulder_yaw_r" class="shoulder"/>
    <motor name="elbow_r" joint="elbow_r" class="elbow"/>
    <motor name="forearm_roll_r" joint="forearm_roll_r" class="wrist"/>
    <motor name="wrist_pitch_r" joint="wrist_pitch_r" class="wrist"/>
    <motor name="wrist_yaw_r" joint="wrist_yaw_r" class="wrist"/>
    <motor name="thumb_abduct_r" joint="thumb_abduct_r" class="finger"/>
    <motor name="thumb_flex_r" joint="thumb_flex_r" class="finger"/>
    <motor name="index_flex_r" joint="index_flex_r" class="finger"/>
    <motor name="index_curl_r" joint="index_curl_r" class="finger"/>
    <motor name="middle_flex_r" joint="middle_flex_r" class="finger"/>
    <motor name="middle_curl_r" joint="middle_curl_r" class="finger"/>
    <motor name="ring_flex_r" joint="ring_flex_r" class="finger"/>
    <motor name="ring_curl_r" joint="ring_curl_r" class="finger"/>
  </actuator>

  <keyframe>
    <!-- Hands resting just above the table, eyes on the teacher. Rows: torso and neck; eyes,
         lids, brows, ears; mouth; left arm and hand; right arm and hand. -->
    <key name="home"
      qpos="0 0 0 0 0 0 -0.12
        -0.014 -0.196 0.056 -0.196 0 0 0 0 0 0 0 0 0 0.1 0 0.1
        0 0 0 0 0 0 0 0 0 0 0 0
        0.2 0.2 0 1.4 0 -0.3 0 0.3 0 0.3 0.3 0.5 0.5 0.6 0.5
        0.2 0.2 0 1.4 0 -0.3 0 0.3 0 0.3 0.3 0.5 0.5 0.6 0.5"/>
  </keyframe>
</mujoco>

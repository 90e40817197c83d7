<mujoco model="leo scene">
  <!-- Leo on its stool behind the table, the teacher across it. Buttons are added per trial
       by description.scene.build_scene. -->
  <include file="leo.xml"/>

  <statistic center="0.35 0 0.85" extent="0.9"/>

  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.4 0.4 0.4" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="150" elevation="-20" offwidth="1280" offheight="720"/>
    <quality shadowsize="0" offsamples="0" numslices="12" numstacks="8"/>
  </visual>

  <asset>
    <!-- Plain colours for the large surfaces: texture sampling over most of the frame is what
         costs most in CPU rendering; Leo keeps its fur. -->
    <material name="groundplane" rgba="0.3 0.28 0.26 1" specular="0"/>
    <material name="wood" rgba="0.55 0.41 0.28 1" specular="0.2"/>
    <material name="stool" rgba="0.22 0.22 0.25 1" specular="0.3"/>
    <material name="wall" rgba="0.62 0.68 0.74 1" specular="0"/>
    <material name="shirt" rgba="0.2 0.35 0.6 1" specular="0.1"/>
    <material name="teacher_skin" rgba="0.87 0.7 0.58 1" specular="0.15"/>
    <material name="hair" rgba="0.2 0.14 0.1 1"/>
    <material name="trousers" rgba="0.2 0.2 0.24 1"/>
  </asset>

  <default>
    <default class="scenery">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
    <default class="world_collision">
      <geom contype="2" conaffinity="1" group="3" condim="3" rgba="0.5 0.5 0.5 0.3"/>
    </default>
  </default>

  <worldbody>
    <light name="key" pos="0.6 -0.6 2.2" dir="-0.2 0.3 -1" diffuse="0.6 0.6 0.6"
      castshadow="false"/>
    <!-- A finite room: a coarse render grid and no skybox keep CPU rendering fast. -->
    <geom name="floor" class="scenery" type="plane" size="2.5 2.5 0.5" material="groundplane"/>
    <geom name="back_wall" class="scenery" type="plane" size="2.5 1.2 0.5" pos="-0.9 0 1.2"
      xyaxes="0 1 0 0 0 1" material="wall"/>
    <geom name="side_wall_l" class="scenery" type="plane" size="2.5 1.2 0.5" pos="0 1.6 1.2"
      xyaxes="1 0 0 0 0 1" material="wall"/>
    <geom name="side_wall_r" class="scenery" type="plane" size="2.5 1.2 0.5" pos="0 -1.6 1.2"
      xyaxes="-1 0 0 0 0 1" material="wall"/>
    <geom name="front_wall" class="scenery" type="plane" size="2.5 1.2 0.5" pos="2.2 0 1.2"
      xyaxes="0 -1 0 0 0 1" material="wall"/>
    <geom name="ceiling" class="scenery" type="plane" size="2.5 2.5 0.5" pos="0 0 2.4"
      zaxis="0 0 -1" material="wall"/>
    <geom name="stool" class="scenery" type="cylinder" size="0.1 0.27" pos="-0.03 0 0.27"
      material="stool"/>

    <body name="table" pos="0.4 0 0">
      <geom name="table_top" class="world_collision" type="box" size="0.28 0.42 0.02"
        pos="0 0 0.64"/>
      <geom name="table_top_visual" class="scenery" type="box" size="0.28 0.42 0.02"
        pos="0 0 0.64" material="wood"/>
      <geom name="leg_fl" class="scenery" type="box" size="0.02 0.02 0.31" pos="0.24 0.38 0.31" material="wood"/>
      <geom name="leg_fr" class="scenery" type="box" size="0.02 0.02 0.31" pos="0.24 -0.38 0.31" material="wood"/>
      <geom name="leg_bl" class="scenery" type="box" size="0.02 0.02 0.31" pos="-0.24 0.38 0.31" material="wood"/>
      <geom name="leg_br" class="scenery" type="box" size="0.02 0.02 0.31" pos="-0.24 -0.38 0.31" material="wood"/>
    </body>

    <!-- The teacher: torso fixed, head and pointing arm as mocap bodies. -->
    <geom name="teacher_torso" class="scenery" type="capsule" size="0.12 0.22" pos="1.08 0.02 0.88"
      material="shirt"/>
    <geom name="teacher_leg_l" class="scenery" type="capsule" size="0.055"
      fromto="1.1 -0.06 0.62 1.1 -0.07 0.05" material="trousers"/>
    <geom name="teacher_leg_r" class="scenery" type="capsule" size="0.055"
      fromto="1.1 0.1 0.62 1.1 0.11 0.05" material="trousers"/>
    <body name="teacher_head" mocap="true" pos="1.06 0.02 1.32">
      <geom name="teacher_face" class="scenery" type="ellipsoid" size="0.09 0.08 0.11"
        material="teacher_skin"/>
      <geom name="teacher_hair" class="scenery" type="ellipsoid" size="0.095 0.085 0.06"
        pos="0.01 0 0.06" material="hair"/>
      <geom name="teacher_eye_l" class="scenery" type="sphere" size="0.012" pos="-0.08 -0.03 0.02"
        rgba="0.1 0.1 0.1 1"/>
      <geom name="teacher_eye_r" class="scenery" type="sphere" size="0.012" pos="-0.08 0.03 0.02"
        rgba="0.1 0.1 0.1 1"/>
      <site name="teacher_face" pos="-0.09 0 0.02" size="0.005" group="4"/>
    </body>
    <!-- The arm's x axis is the pointing ray; its origin is the teacher's shoulder. -->
    <body name="teacher_arm" mocap="true" pos="1.04 -0.13 1.14" quat="0.7071068 0 0.7071068 0">
      <geom name="teacher_upper_arm" class="scenery" type="capsule" size="0.04"
        fromto="0 0 0 0.28 0 0" material="shirt"/>
      <geom name="teacher_forearm" class="scenery" type="capsule" size="0.032"
        fromto="0.28 0 0 0.5 0 0" material="teacher_skin"/>
      <geom name="teacher_finger" class="scenery" type="capsule" size="0.01"
        fromto="0.5 0 0 0.58 0 0" material="teacher_skin"/>
      <site name="teacher_fingertip" pos="0.58 0 0" size="0.005" group="4"/>
    </body>

    <!-- front (the video's): Leo's head, hands and the buttons, from beside the teacher's
         right shoulder at a little above the table, close enough that at 640x480 Leo's head is
         about 100 px tall and a button over 20 px across; the teacher's pointing arm reaches in
         from the right. close: Leo's face and hands at the buttons. -->
    <camera name="close" pos="0.9 -0.62 1.2" xyaxes="0.7071 0.7071 0 -0.2453 0.2453 0.9379"
      fovy="50"/>
    <camera name="front" pos="0.98 -0.45 1.1" xyaxes="0.5161 0.8565 0 -0.2183 0.1315 0.9670"
      fovy="40"/>
  </worldbody>
</mujoco>

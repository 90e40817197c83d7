<mujoco model="button">
  <!-- A push button: a cap on a spring-returned slide joint and an LED on the housing.

       The spring's rest length sits above the joint's upper stop, so the cap rests preloaded
       against the stop and returns there when released. Cap and housing share the world's
       contact bits (contype 2, conaffinity 1), so they never collide with each other, only
       with Leo. The LED is a ring on the housing around the cap, visual only: when the button
       is ON, leo.sim.world switches the ring and the cap to glowing materials, so the state
       reads at a glance even at 640x480 from across the room. -->
  <compiler angle="radian" autolimits="true"/>

  <default>
    <default class="button">
      <geom contype="2" conaffinity="1" condim="3" friction="1 0.02 0.001" solref="0.004 1"/>
      <joint type="slide" axis="0 0 1" range="-0.01 0" stiffness="250" springref="0.004"
        damping="1.5" armature="0.001" solreflimit="0.004 1"/>
      <default class="led">
        <geom type="cylinder" size="0.027 0.0015" contype="0" conaffinity="0" group="2"
          material="led_off"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="housing" rgba="0.16 0.16 0.18 1" specular="0.4" shininess="0.5"/>
    <material name="led_off" rgba="0.12 0.12 0.12 1" specular="0.8" shininess="0.9"/>
  </asset>

  <worldbody>
    <body name="button" childclass="button">
      <geom name="housing" type="cylinder" size="0.03 0.009" pos="0 0 0.009" material="housing"
        mass="0.1"/>
      <geom name="led" class="led" pos="0 0 0.0185"/>
      <body name="cap" pos="0 0 0.028">
        <joint name="plunger"/>
        <geom name="cap" type="cylinder" size="0.017 0.006" mass="0.01"/>
        <site name="cap_top" pos="0 0 0.006" size="0.003" group="4"/>
      </body>
    </body>
  </worldbody>
</mujoco>

<scenario name="ramp_up_5deg" duration="34" version="1" expect="pass">
  <description>Flat floor, up a 5 deg ramp (1.6 m, 0.14 m rise) and on along the platform at
    its top, every landing's rise and pitch taken from the terrain under it (terrain="follow").
    At each landing the steps not yet started are fitted again to the ground where the feet
    really are (they fall 6 cm behind the plan by the top), and a landing across the top edge
    is moved so that its ZMP point lies 3 cm inside the face the sole rests on.</description>
  <terrain>
    <ramp x="0.6" length="1.6" width="1.6" angle_deg="5"/>
    <box pos="3.2 0 0.07" size="1.0 0.8 0.07"/>
  </terrain>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk terrain="follow">
    <step lx="0.06" ly="0.18"/>
    <step lx="0.09" ly="0.18" repeat="30"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>

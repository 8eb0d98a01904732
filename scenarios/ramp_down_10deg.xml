<scenario name="ramp_down_10deg" duration="30" version="1" expect="pass">
  <description>From a 0.14 m platform (that of the 5 deg ramps) down a 10 deg ramp (0.8 m) and
    0.6 m on along the floor, every landing's drop and pitch taken from the terrain under it
    (terrain="follow"). The trailing foot, still on the platform as the leading one lands on
    the slope, turns 24 deg toe-down (toe-off peaking at a quarter of the swing, the heel
    rising through the whole double support) so its ankle stays inside -25 deg; the ZMP point
    sits 1 cm behind the sole centre (not 4 cm: going down, a point that far back leaves the
    ZMP drifting onto the heels).</description>
  <terrain>
    <box pos="-0.6 0 0.0705" size="1.2 0.8 0.0705"/>
    <ramp x="0.6" z="0.1411" length="0.8" width="1.6" angle_deg="-10"/>
  </terrain>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk terrain="follow">
    <step lx="0.02" ly="0.18"/>
    <step lx="0.09" ly="0.18" repeat="22"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>

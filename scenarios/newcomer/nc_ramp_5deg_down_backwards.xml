<scenario name="nc_ramp_5deg_down_backwards" duration="20" version="1" expect="pass">
  <description>Backwards off a platform and down a 5 deg ramp onto the floor, 0.1 m steps of
    1.0 s, every landing taken from the terrain. Written from the format v1 reference alone,
    as a newcomer would: only v1's gait attributes, the planner shapes the rest. Each step
    back lands toe first (toe_off_reversed "backwards", chosen by the shaping): landed heel
    first, the foot that lands on the slope behind the hip bent its ankle 3.9 deg past its
    range and the plan was refused (rh1bench plan, issue 17).</description>
  <terrain>
    <box pos="0.4 0 0.0525" size="0.6 0.8 0.0525"/>
    <ramp x="-1.4" z="0" length="1.2" width="1.6" angle_deg="5"/>
  </terrain>
  <gait step_time="1.0" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="-0.05" ly="0.18"/>
    <step lx="-0.1" ly="0.18" repeat="15"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>

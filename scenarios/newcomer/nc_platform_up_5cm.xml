<scenario name="nc_platform_up_5cm" duration="20" version="1" expect="pass">
  <description>Onto a 5 cm platform 1.05 m ahead and on across it, in 0.10 m steps of 1.0 s:
    terrain following moves the landing that would straddle the edge ahead onto the platform.
    Written from the format v1 reference alone, as a newcomer would: only v1's gait
    attributes, the planner shapes the rest.</description>
  <terrain>
    <box pos="2.05 0 0.025" size="1.0 0.8 0.025"/>
  </terrain>
  <gait step_time="1.0" double_support="0.25" swing_height="0.05"/>
  <walk terrain="follow">
    <step lx="0.10" ly="0.18" repeat="16"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

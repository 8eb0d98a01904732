<scenario name="nc_ramp_8deg_plateau" duration="40" version="1" expect="pass">
  <description>Up an 8 deg ramp, across a 0.8 m plateau and down an 8 deg ramp, in 0.09 m steps
    of 0.9 s. Written from the format v1 reference alone, as a newcomer would: only v1's gait
    attributes, the planner shapes the rest.</description>
  <terrain>
    <ramp x="0.5" length="0.8" width="1.6" angle_deg="8"/>
    <box pos="1.7 0 0.0562165" size="0.4 0.8 0.0562165"/>
    <ramp x="2.1" z="0.112433" length="0.8" width="1.6" angle_deg="-8"/>
  </terrain>
  <gait step_time="0.9" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="0.09" ly="0.18" repeat="37"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

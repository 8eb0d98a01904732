<scenario name="nc_ramp_6deg_plateau" duration="30" version="1" expect="pass">
  <description>Up a 6 deg ramp, across a plateau and down a 6 deg ramp. Written from the format v1 reference alone, as a newcomer would: only
    v1's gait attributes, the planner shapes the rest.</description>
  <terrain>
    <ramp x="0.5" length="1.0" width="1.6" angle_deg="6"/>
    <box pos="1.9 0 0.05255" size="0.4 0.8 0.05255"/>
    <ramp x="2.3" z="0.10511" length="1.0" width="1.6" angle_deg="-6"/>
  </terrain>
  <gait step_time="0.8" double_support="0.2" com_height="0.72" swing_height="0.04" preview="1.6"/>
  <walk terrain="follow">
    <step lx="0.08" ly="0.18" repeat="32"/>
    <step lx="0" ly="0.18"/>
  </walk>

  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

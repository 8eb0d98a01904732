<scenario name="nc_ramp_4deg_onto_plateau" duration="30" version="1" expect="pass">
  <description>Up a 1.5 m ramp of 4 deg onto a plateau, in 0.10 m steps of 0.8 s. Written from
    the format v1 reference alone, as a newcomer would: only v1's gait attributes, the
    planner shapes the rest.</description>
  <terrain>
    <ramp x="0.6" length="1.5" width="1.6" angle_deg="4"/>
    <box pos="3.1 0 0.05245" size="1.0 0.8 0.05245"/>
  </terrain>
  <gait step_time="0.8" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="0.10" ly="0.18" repeat="26"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

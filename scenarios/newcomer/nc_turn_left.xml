<scenario name="nc_turn_left" duration="12" version="1" expect="pass">
  <description>Turning on the spot to the left, 90 deg. Written from the format v1 reference alone, as a newcomer would: only
    v1's gait attributes, the planner shapes the rest.</description>

  <gait step_time="0.8" double_support="0.2" com_height="0.72" swing_height="0.04" preview="1.6"/>
  <walk>
    <step lx="0" ly="0.18" yaw_deg="10" repeat="9"/>
    <step lx="0" ly="0.18"/>
  </walk>

  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

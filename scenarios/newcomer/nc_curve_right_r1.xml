<scenario name="nc_curve_right_r1" duration="18" version="1" expect="pass">
  <description>A curve of radius 1 m to the right. Written from the format v1 reference alone, as a newcomer would: only
    v1's gait attributes, the planner shapes the rest.</description>

  <gait step_time="0.8" double_support="0.2" com_height="0.72" swing_height="0.04" preview="1.6"/>
  <walk first="right">
    <step lx="0.10" ly="0.18" yaw_deg="-5.7" repeat="18"/>
    <step lx="0" ly="0.18"/>
  </walk>

  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

<scenario name="nc_backward_0.12m_1.0s" duration="18" version="1" expect="pass">
  <description>Backwards in twelve 0.12 m steps of 1.0 s, then a closing step. Written from the
    format v1 reference alone, as a newcomer would: only v1's gait attributes (no com_height),
    the planner shapes the rest. Its rules' start is 2.9 target margins past the ankle's range,
    and the fit it finds keeps no room: l_ankle_pitch 0.01 deg inside -25 deg in the plan
    (score 0.00), which the run keeps.</description>
  <gait step_time="1.0" double_support="0.2" swing_height="0.05"/>
  <walk>
    <step lx="-0.12" ly="0.18" repeat="12"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

<scenario name="nc_backward_curve_left" duration="16" version="1" expect="pass">
  <description>Backwards along a curve to the left, 0.06 m steps turning 5 deg each. Written
    from the format v1 reference alone, as a newcomer would: only v1's gait attributes, the
    planner shapes the rest.</description>
  <gait step_time="0.8" double_support="0.2" swing_height="0.04"/>
  <walk>
    <step lx="-0.06" ly="0.18" yaw_deg="5" repeat="14"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

<scenario name="nc_curve_left_r0.8" duration="26" version="1" expect="pass">
  <description>A curve of radius 0.8 m to the left, half a circle: 0.12 m steps of 1.0 s turning
    8.6 deg each (0.12 m / 0.8 m = 0.15 rad), then a closing step. Written from the format v1
    reference alone, as a newcomer would: only v1's gait attributes (no com_height), the
    planner shapes the rest.</description>
  <gait step_time="1.0" double_support="0.2" swing_height="0.05"/>
  <walk>
    <step lx="0.12" ly="0.18" yaw_deg="8.6" repeat="20"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

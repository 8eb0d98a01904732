<scenario name="nc_curve_up_ramp_5deg" duration="30" version="1" expect="pass">
  <description>Up a 5 deg ramp onto a plateau while curving left, 3 deg a step (about
    1.9 m radius), so that the feet cross the slope at an angle and roll with it. Written from
    the format v1 reference alone, as a newcomer would: only v1's gait attributes, no
    com_height; the planner shapes the rest.</description>
  <terrain>
    <ramp x="0.4" length="2.0" width="3.0" angle_deg="5"/>
    <box pos="3.4 0 0.0875" size="1.0 1.5 0.0875"/>
  </terrain>
  <gait step_time="0.9" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="0.06" ly="0.18"/>
    <step lx="0.10" ly="0.18" yaw_deg="3" repeat="24"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

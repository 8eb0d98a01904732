<scenario name="nc_straight_0.2m_steps" duration="16" version="1" expect="pass">
  <description>Straight on in 0.2 m steps of 1.0 s, at the long end of the paper's
    0.15-0.20 m at 0.8-1.0 s. Written from the format v1 reference alone, as a newcomer
    would: only v1's gait attributes, the planner shapes the rest.</description>
  <gait step_time="1.0" double_support="0.2" swing_height="0.04"/>
  <walk>
    <step lx="0.12" ly="0.18"/>
    <step lx="0.2" ly="0.18" repeat="5"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

<scenario name="nc_straight_0.9kmh" duration="14" version="1" expect="fail" expect_reason="joint_limits">
  <description>Straight ahead at 0.9 km/h: 0.19 m steps every 0.76 s. A finding about the planner: its best shaping (40 coarse plans) leaves the trailing ankle 0.001 deg past -25 deg at the second step in the fine plan check, so the plan refuses it. Written from the format v1 reference alone, as a newcomer would: only
    v1's gait attributes, the planner shapes the rest.</description>

  <gait step_time="0.76" double_support="0.15" swing_height="0.04"/>
  <walk>
    <step lx="0.10" ly="0.18"/>
    <step lx="0.19" ly="0.18" repeat="12"/>
    <step lx="0" ly="0.18"/>
  </walk>

  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

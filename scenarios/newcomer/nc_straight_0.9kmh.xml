<scenario name="nc_straight_0.9kmh" duration="14" version="1" expect="pass">
  <description>Straight ahead at 0.9 km/h: 0.19 m steps every 0.76 s. Written from the format
    v1 reference alone, as a newcomer would: only v1's gait attributes, the planner shapes the
    rest. A narrow fit: the shaping's first 40 plans leave the trailing ankle past -25 deg, and
    its rescue (27 plans more, every limit a constraint of its own) finds one with the swing knee
    at 0.95 x its speed limit and 1.0 deg of ankle range to spare (rh1bench plan prints it).</description>

  <gait step_time="0.76" double_support="0.15" swing_height="0.04"/>
  <walk>
    <step lx="0.10" ly="0.18"/>
    <step lx="0.19" ly="0.18" repeat="12"/>
    <step lx="0" ly="0.18"/>
  </walk>

  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

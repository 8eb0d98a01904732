<scenario name="nc_straight_0.2m_steps_1.2s" duration="20" version="1" expect="pass">
  <description>Straight on in 0.2 m steps of 1.2 s: nc_straight_0.2m_steps' steps, slower.
    Written from the format v1 reference alone, as a newcomer would: only v1's gait
    attributes, the planner shapes the rest. From the rules' values the first search and the
    rescue end with a foot out of reach (228 plans), although fits exist (the same steps at
    1.0 s fit in 46 plans): a plan out of reach scored by its first tick's shortfall, a tick's
    travel past the leg's 0.58 m, leaves a search little to follow. The shaping's retry,
    scoring each such plan by the walk's worst shortfall, fits it (0.45, 208 plans more).</description>
  <gait step_time="1.2" double_support="0.2" swing_height="0.04"/>
  <walk>
    <step lx="0.1" ly="0.18"/>
    <step lx="0.2" ly="0.18" repeat="8"/>
    <step lx="0.1" ly="0.18"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

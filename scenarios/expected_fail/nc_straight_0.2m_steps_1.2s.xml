<scenario name="nc_straight_0.2m_steps_1.2s" duration="20" version="1" expect="fail" expect_reason="joint_limits">
  <description>Straight on in 0.2 m steps of 1.2 s: nc_straight_0.2m_steps' steps, slower.
    Written from the format v1 reference alone, as a newcomer would. A finding about the
    planner's search, not about Rh-1: refused by the plan check, a foot out of reach, although
    fits exist (the same walk at 1.0 s fits in 46 plans; at 1.2 s with toe_off_lead="0.1" or
    toe_off_deg="26.57" written, the search fits it in 40 or 66 plans), and the plan check's
    nearest fit says 0.195 m steps fit. From the rules' values the
    first search ends out of reach and the rescue's local and global searches find no fit: a
    plan out of reach scores by its first tick's shortfall, a tick's travel past the leg's
    0.58 m, so the search has almost nothing to follow. Scored by the walk's worst shortfall
    instead (branch experiments/worst-reach-shortfall) it fits, but two suite walks then fail
    in closed loop.</description>
  <gait step_time="1.2" double_support="0.2" swing_height="0.04"/>
  <walk>
    <step lx="0.1" ly="0.18"/>
    <step lx="0.2" ly="0.18" repeat="8"/>
    <step lx="0.1" ly="0.18"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

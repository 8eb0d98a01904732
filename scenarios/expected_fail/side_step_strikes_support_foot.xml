<scenario name="side_step_strikes_support_foot" duration="8" version="1" expect="fail" expect_reason="self_collision">
  <description>Steps with the feet's centres only 0.10 m apart: the 0.13 m wide soles overlap,
    so each swing foot strikes the support foot (the paper's internal collision). The plan's
    clearance check is turned off for this file so the strike is simulated and judged.</description>
  <gait step_time="0.8" double_support="0.1" toe_off_deg="14" zmp_offset_x="-0.04" swing_height="0.025"/>
  <walk collision_check="off">
    <step lx="0.10" ly="0.10" repeat="4"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>

<scenario name="walk_torque_over_nominal" duration="12" version="1" expect="fail" expect_reason="torque">
  <description>Quick 0.5 s steps (0.1 s double support): the swing leg's acceleration needs
    more hip pitch torque than its 44.8 N m nominal. Judged on the plan's predicted torques,
    before any physics.</description>
  <gait shaping="off" step_time="0.5" double_support="0.1" toe_off_deg="14" zmp_offset_x="-0.04" swing_height="0.025"/>
  <walk>
    <step lx="0.06" ly="0.18"/>
    <step lx="0.12" ly="0.18" repeat="10"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>

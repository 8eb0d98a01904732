<scenario name="walk_step_too_long" duration="8" version="1" expect="fail" expect_reason="joint_limits">
  <description>A 0.6 m step: far beyond what the 0.30 + 0.28 m legs can reach from a 0.75 m
    COM. The plan check must refuse it before any physics, naming the step and the joint
    (run --force simulates it anyway).</description>
  <gait step_time="0.8" double_support="0.2" toe_off_deg="12" swing_height="0.025"/>
  <walk>
    <step lx="0.3" ly="0.18"/>
    <step lx="0.6" ly="0.18" repeat="3"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>

<scenario name="walk_pushed_over" duration="10" version="1" expect="fail" expect_reason="fall">
  <description>A 300 N sideways shove on the torso for 0.3 s (90 N s) in the middle of a
    single support while walking at 0.1 m per step: far beyond what the stabilizer can
    absorb, so the walk must be judged as a fall.</description>
  <gait step_time="0.8" double_support="0.1" toe_off_deg="14" zmp_offset_x="-0.04" swing_height="0.025"/>
  <walk>
    <step lx="0.05" ly="0.18"/>
    <step lx="0.10" ly="0.18" repeat="8"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <push at="2.45" body="torso" force="0 300 0" duration="0.3"/>
  </events>
</scenario>

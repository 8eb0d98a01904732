<scenario name="push_50Ns" duration="10" version="1" expect="fail" expect_reason="fall">
  <description>A 500 N sideways shove on the torso for 0.1 s (50 N s) at mid single support
    while walking 0.10 m steps: five times the largest impulse the stepping strategy survives
    (10 N s), so the walk must be judged a fall.</description>
  <gait step_time="0.8" double_support="0.1" toe_off_deg="14" toe_off_lead="0.05"
        zmp_offset_x="-0.04" swing_height="0.025"/>
  <walk>
    <step lx="0.05" ly="0.18"/>
    <step lx="0.10" ly="0.18" repeat="8"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <push at="4.30" body="torso" force="0 -500 0" duration="0.1"/>
  </events>
</scenario>

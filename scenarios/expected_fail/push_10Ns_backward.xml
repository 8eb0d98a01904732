<scenario name="push_10Ns_backward" duration="14" version="1" expect="fail" expect_reason="zmp_margin">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) backwards, at mid single support. The stance ankle catches
    the divergent component inside its heel; the flying foot, placed in the world and its landing
    moved 9 cm back and kept there, lands flat 1 cm ahead of the stance foot with the DCM 1.5 cm
    inside its heel, and the walk goes on without a fall (0.98 x nominal, 0.010 m final error).
    It fails on the ZMP margin alone: in the double support after the landing (0 mm at
    4.774-4.805 s) both soles stand on their heels, pulled there by the leg IK from the plan's
    pelvis, 4.5 cm ahead of the body. A finding (issue 13): it needs a plan started again from
    the pushed state (docs/control-tick.md, "Pushed backwards").</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025"/>
  <walk>
    <step lx="0.05" ly="0.18"/>
    <step lx="0.10" ly="0.18" repeat="10"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <push at="4.30" body="torso" force="-100 0 0" duration="0.1"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>

<scenario name="push_10Ns_backward" duration="14" version="1" expect="fail" expect_reason="zmp_margin">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) backwards, at mid single support. The stance ankle catches
    the divergent component 2 cm inside its heel (at -9.1 cm from the sole's centre, 4.54 s) with
    its centre of pressure 8-11 mm inside; the flying foot, its landing moved 6 cm back, still
    lands 4 cm ahead, and the weight goes onto it while the DCM is still behind its heel. The
    other foot lifts with the body 6 cm behind its plan, the new stance heel rises at 5.40 s (ZMP
    margin 0; first under 5 mm at 5.22 s) and the walk falls at 7.2 s.
    A finding (issue 13): it needs a plan started again from the pushed state, not a walk
    whose references the body lags by 6 cm (docs/envelope.md).</description>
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

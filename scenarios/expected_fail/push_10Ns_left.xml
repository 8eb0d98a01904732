<scenario name="push_10Ns_left" duration="14" version="1" expect="fail" expect_reason="zmp_margin">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) to the left, towards the flying foot. The ankles' whole command is held to 0.9 x their rating
    (before that the stance ankle roll reached 2.47 x nominal), and no joint passes nominal;
    but the swing foot lands 0.18 s early, 3 cm further out, the body runs 3 cm past the
    plan's COM, and the legs pulling it back push the landed sole's centre of pressure onto its
    outer edge (the ankle roll at its cap, 15.8 N m): no ZMP margin from t = 4.86 s.
    A finding (issue 13): the arms' angular momentum, tried, moves the COM 1.5 cm but not
    this (docs/control-tick.md).</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025"/>
  <walk>
    <step lx="0.05" ly="0.18"/>
    <step lx="0.10" ly="0.18" repeat="10"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <push at="4.30" body="torso" force="0 100 0" duration="0.1"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="front"/>
</scenario>

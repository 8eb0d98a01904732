<scenario name="push_10Ns_right" duration="14" version="1" expect="fail" expect_reason="zmp_margin">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) to the right, towards the stance foot. The ankles' whole command is held to 0.9 x their rating
    (before that the stance ankle roll reached 2.42 x nominal) and the next lift-off waits
    0.3 s for the body to come over the landed foot, so the walk goes on and no joint passes
    nominal; but in that long double support the ZMP touches the support's front edge for
    3 ms at t = 5.117 s (the landed ankle pitch 48 N m toe-down) and the inner edge of the
    landed sole as the other foot lifts at 5.23 s. Without the wait it falls.
    A finding (issue 13).</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025"/>
  <walk>
    <step lx="0.05" ly="0.18"/>
    <step lx="0.10" ly="0.18" repeat="10"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <push at="4.30" body="torso" force="0 -100 0" duration="0.1"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="front"/>
</scenario>

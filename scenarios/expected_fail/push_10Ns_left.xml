<scenario name="push_10Ns_left" duration="14" version="1" expect="fail" expect_reason="torque">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) to the left, towards the flying foot. The stance ankle roll is at 0.9 x its 17.6 N m
    rating 0.04 s after the push starts (that moves the ZMP 3.7 cm under the body's weight,
    against a 5.5 cm jump of the divergent component); the body rolls, the swing foot lands
    0.18 s early, the ZMP reaches an edge at t = 4.84 s and the ankle roll 2.9 x nominal at 4.89 s.
    A finding (issue 13): 10 N s from any side needs step timing from the divergent component
    and angular momentum from the hips and arms, which the controller does not have yet.</description>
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

<scenario name="push_10Ns_right" duration="14" version="1" expect="fail" expect_reason="torque">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) to the right, towards the stance foot. As to the left, and the flying foot may move
    only 3 cm inwards: the ZMP on an edge at t = 4.83 s, ankle roll 2.2 x nominal at 5.02 s.
    A finding (issue 13): 10 N s from any side needs step timing from the divergent component
    and angular momentum from the hips and arms, which the controller does not have yet.</description>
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

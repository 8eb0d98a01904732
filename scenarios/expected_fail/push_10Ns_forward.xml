<scenario name="push_10Ns_forward" duration="14" version="1" expect="fail" expect_reason="torque">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) forwards. The flying left foot's landing moves 0.12 m further on and the foot meets
    the ground 0.27 s early, still moving (543 N): r_hip_pitch 1.03 x nominal at t = 4.52 s,
    and 3.7 mm of ZMP margin at 4.78 s.
    A finding (issue 13): 10 N s from any side needs step timing from the divergent component
    and angular momentum from the hips and arms, which the controller does not have yet.</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025"/>
  <walk>
    <step lx="0.05" ly="0.18"/>
    <step lx="0.10" ly="0.18" repeat="10"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <push at="4.30" body="torso" force="100 0 0" duration="0.1"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>

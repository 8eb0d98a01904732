<scenario name="push_10Ns_forward" duration="14" version="1" expect="fail" expect_reason="torque">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) forwards. The flying left foot's landing moves 0.12 m further on, and the plan's double
    support, with the foot's planned load, begins before the foot is down. The ankles' balance
    torque acts through the load each foot bears (through the planned load it rolled the flying
    foot to its cap and the foot landed on its edge, 2.2 x nominal ankle roll). What binds now:
    r_hip_pitch 1.07 x nominal at t = 4.53 s, 0.2 s after the push starts, and no ZMP margin
    at the landing (t = 4.81 s).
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

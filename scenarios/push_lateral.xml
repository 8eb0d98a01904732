<scenario name="push_lateral" duration="14" version="1" expect="pass">
  <description>Walking 0.10 m steps, a 50 N shove on the torso for 0.1 s (5 N s) towards the
    right at mid single support on the right foot, then walking on. The ankles balance up to
    90 % of their rated torque; the rest of the divergent-component error moves the flying
    left foot's landing (stepping strategy). Only format v1's gait is written; the planner shapes the
    rest (rh1bench plan prints it).</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025"/>
  <walk>
    <step lx="0.05" ly="0.18"/>
    <step lx="0.10" ly="0.18" repeat="10"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <push at="4.30" body="torso" force="0 -50 0" duration="0.1"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="front"/>
</scenario>

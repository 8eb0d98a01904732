<scenario name="push_10Ns_forward" duration="14" version="1" expect="pass">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) forwards
    at t = 4.30 s, mid single support on the right foot (issue 13). The stepping moves the
    flying left foot's landing 4 cm further on, and once the divergent component runs
    ahead of the plan by more than the stepping's 12 mm trigger, that leg's IK works from the
    sagittal part of the estimated pelvis (lag/control/swing_leg_base): the foot is placed in
    the world, keeps its height while the body tips forward and lands at its time on the moved
    spot. From the plan's pelvis it touched the ground 0.19 s early, before the landing the
    stepping had moved (12 cm then), bounced and landed again 0.3 s later with 1200 N:
    r_hip_pitch 1.07 x nominal and no ZMP margin.</description>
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

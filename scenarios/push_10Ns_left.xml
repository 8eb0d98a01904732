<scenario name="push_10Ns_left" duration="14" version="1" expect="pass">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) to the left, towards the flying foot, at mid single support. The stepping
    moves the flying foot's landing out; in this step only, that foot is placed in the world
    (the estimate's roll and sideways offset, as a foot pushed ahead is for its pitch) and its
    swing is raised 1.5 cm, so the body rolling over it no longer brings it down early and
    short. The stance ankle keeps its sole's centre of pressure inside while the divergent
    component is over the sole (docs/control-tick.md section 8). Around it: 9 to 10.5 N s
    pass, 11 falls; pushed 50 ms earlier it falls, 50 ms later it meets 1.02 x hip roll.
    Only format v1's gait is written; the planner shapes the rest.</description>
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

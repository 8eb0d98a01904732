<scenario name="push_10Ns_right" duration="14" version="1" expect="pass">
  <description>push_lateral's walk with a 100 N shove on the torso for 0.1 s (10 N s) to the right, towards the stance foot, at mid single support. The divergent
    component stays over the stance foot, and its ankle, held to 0.9 x its rating, gives way
    instead of rolling the foot; the flying foot lands 1 cm further in, and the next lift-off
    waits for the body to come over it (a double support of 0.27 s instead of 0.1) while both
    ankles keep their soles' centres of pressure inside (docs/control-tick.md sections 8
    and 10). Only format v1's gait is
    written; the planner shapes the rest.</description>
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

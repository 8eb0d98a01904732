<scenario name="push_ramp_up_5deg_backward" duration="34" version="1" expect="fail" expect_reason="zmp_margin">
  <description>ramp_up_5deg's walk up the 5 deg ramp with a 50 N shove on the torso for 0.1 s (5 N s)
    backwards (down the slope) at t = 8.27 s, mid single support on the left foot a quarter of the way up the
    slope. Stepping works on followed terrain: the divergent-component error moves the flying
    right foot's landing, onto the ground at the moved spot (the same face of the ramp, its ZMP
    point the edge clearance from the top edge; the steps after it fitted again from it).
    A finding, not yet passing: the ZMP sits on the stance foot's heel edge from t = 8.50 to
    8.61 s, before the moved landing (5 cm back, still 7 cm ahead of the stance foot) takes
    the weight; the ankle pitch torque there is 0.35 x nominal, so the sole, not the motor,
    binds. Catching it needs the landing behind the stance foot sooner (larger, earlier
    moves or step timing from the DCM).</description>
  <terrain>
    <ramp x="0.6" length="1.6" width="1.6" angle_deg="5"/>
    <box pos="3.2 0 0.07" size="1.0 0.8 0.07"/>
  </terrain>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk terrain="follow">
    <step lx="0.06" ly="0.18"/>
    <step lx="0.09" ly="0.18" repeat="30"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <push at="8.27" body="torso" force="-50 0 0" duration="0.1"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>

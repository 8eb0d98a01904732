<scenario name="push_ramp_up_5deg_backward" duration="34" version="1" expect="pass">
  <description>ramp_up_5deg's walk up the 5 deg ramp with a 50 N shove on the torso for 0.1 s (5 N s)
    backwards (down the slope) at t = 8.27 s, mid single support on the left foot a quarter of the way up the
    slope. Stepping works on followed terrain: the divergent-component error moves the flying
    right foot's landing, onto the ground at the moved spot (the same face of the ramp, its ZMP
    point the edge clearance from the top edge; the steps after it fitted again from it).
    Backwards the stance heel bears the answer: on the slope the ground's shear moves the
    centre of pressure 1 cm back for the same ankle torque, and the stance ankle is kept to
    what the sole bears 10 mm inside its edges (without that limit the ZMP sat on the heel
    edge from t = 8.50 to 8.61 s at 0.35 x the ankle pitch's rated torque).</description>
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

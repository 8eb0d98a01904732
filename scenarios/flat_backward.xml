<scenario name="flat_backward" duration="16" version="1" expect="pass">
  <description>Twelve steps backwards (0.10 m) on flat ground, then the feet side by side.</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="-0.05" ly="0.18"/>
    <step lx="-0.10" ly="0.18" repeat="11"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

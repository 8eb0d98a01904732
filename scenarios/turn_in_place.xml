<scenario name="turn_in_place" duration="20" version="1" expect="pass">
  <description>Turn 180 degrees on the spot: 18 steps of 10 degrees, then the feet side by side.</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0" ly="0.18" yaw_deg="10" repeat="18"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

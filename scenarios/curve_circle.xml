<scenario name="curve_circle" duration="56" version="1" expect="pass">
  <description>A full circle to the left of radius about 0.95 m (paper Fig. 8): 60 steps of 0.10 m turning 6 degrees each.</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0.05" ly="0.18" yaw_deg="3"/>
    <step lx="0.10" ly="0.18" yaw_deg="6" repeat="59"/>
    <step lx="0" ly="0.18" yaw_deg="3"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

<scenario name="curve_s" duration="30" version="1" expect="pass">
  <description>An S curve (paper Fig. 7b): 0.12 m steps turning 5 degrees to the left, then
    continuously swinging over to 5 degrees to the right.</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0.06" ly="0.18"/>
    <step lx="0.12" ly="0.18" yaw_deg="5" repeat="10"/>
    <step lx="0.12" ly="0.18" yaw_deg="2.5"/>
    <step lx="0.12" ly="0.18" yaw_deg="0"/>
    <step lx="0.12" ly="0.18" yaw_deg="-2.5"/>
    <step lx="0.12" ly="0.18" yaw_deg="-5" repeat="10"/>
    <step lx="0.06" ly="0.18"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

<scenario name="nc_online_commands" duration="20" version="1" expect="pass">
  <description>Step commands while walking: longer, then turning left, then right. Written from the format v1 reference alone, as a newcomer would: only
    v1's gait attributes, the planner shapes the rest.</description>

  <gait step_time="0.8" double_support="0.2" com_height="0.72" swing_height="0.04" preview="1.6"/>
  <walk>
    <step lx="0.08" ly="0.18" repeat="20"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <command at="3.0" lx="0.14"/>
    <command at="7.0" yaw_deg="5"/>
    <command at="11.0" lx="0.10" yaw_deg="-5"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

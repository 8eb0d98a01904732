<scenario name="online_changes" duration="30" version="1" expect="pass">
  <description>Real-time changes while walking (paper §II-C): three commands replace the
    length and direction of every step not yet started: longer and straight, then turning
    left, then short and turning right; the closing step stays square.</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0.06" ly="0.18"/>
    <step lx="0.10" ly="0.18" repeat="28"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <command at="4.0" lx="0.16"/>
    <command at="9.0" lx="0.12" yaw_deg="6"/>
    <command at="15.0" lx="0.08" yaw_deg="-8"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

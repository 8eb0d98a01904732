<scenario name="nc_command_reverse" duration="24" version="1" expect="pass">
  <description>Walks forward in 0.10 m steps; a command at 6 s turns every step not yet
    started into a 0.08 m step backwards, so the walk reverses while it goes on. Written from
    the format v1 reference alone, as a newcomer would: only v1's gait attributes, no
    com_height; the planner shapes the rest, the commanded steps included.</description>
  <gait step_time="0.8" double_support="0.2"/>
  <walk>
    <step lx="0.10" ly="0.18" repeat="20"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <command at="6.0" lx="-0.08"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

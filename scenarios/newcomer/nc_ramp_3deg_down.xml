<scenario name="nc_ramp_3deg_down" duration="26" version="1" expect="pass">
  <description>From a platform down a 3 deg ramp onto the floor, 0.1 m steps, every landing
    taken from the terrain. Written from the format v1 reference alone, as a newcomer would:
    only v1's gait attributes, the planner shapes the rest.</description>
  <terrain>
    <box pos="-0.6 0 0.042" size="1.2 0.8 0.042"/>
    <ramp x="0.6" z="0.084" length="1.6" width="1.6" angle_deg="-3"/>
  </terrain>
  <gait step_time="0.8" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="0.1" ly="0.18" repeat="24"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

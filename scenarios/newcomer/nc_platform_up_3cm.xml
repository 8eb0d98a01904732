<scenario name="nc_platform_up_3cm" duration="20" version="1" expect="pass">
  <description>Onto a 3 cm platform and on across it, in 0.10 m steps of 1.0 s: the platform's
    edge falls under the middle of a landing sole, and terrain following moves that landing
    ahead onto the platform. Written from the format v1 reference alone, as a newcomer would:
    only v1's gait attributes, the planner shapes the rest.</description>
  <terrain>
    <box pos="2.0 0 0.015" size="1.0 0.8 0.015"/>
  </terrain>
  <gait step_time="1.0" double_support="0.25" swing_height="0.05"/>
  <walk terrain="follow">
    <step lx="0.10" ly="0.18" repeat="16"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

<scenario name="nc_platform_up_4cm" duration="20" version="1" expect="fail" expect_reason="zmp_margin">
  <description>Onto a 4 cm platform 1.0 m ahead, in 0.10 m steps of 1.0 s, written as a newcomer
    would. A finding about the planner: terrain following moves the landing that would
    straddle the edge 17 cm ahead onto the platform, and the long step up (0.27 m) leaves the
    plan 1.7 mm of toe bearing as the rear foot lifts; in closed loop the ZMP comes 4.1 mm from
    the front heel there (10.01 s), short of the 5 mm asked. The same platform 5 cm nearer or
    further passes, and 3 and 5 cm platforms (scenarios/newcomer/nc_platform_up_*). Before
    the move went beyond 6 cm, the landing's ZMP point was 5.7 cm off the platform and the
    walk fell.</description>
  <terrain>
    <box pos="2.0 0 0.02" size="1.0 0.8 0.02"/>
  </terrain>
  <gait step_time="1.0" double_support="0.25" swing_height="0.05"/>
  <walk terrain="follow">
    <step lx="0.10" ly="0.18" repeat="16"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

<scenario name="nc_platform_up_4cm" duration="20" version="1" expect="pass">
  <description>Onto a 4 cm platform 1.0 m ahead, in 0.10 m steps of 1.0 s. Written from the
    format v1 reference alone, as a newcomer would: only v1's gait attributes, the planner
    shapes the rest. Terrain following moves the landing that would straddle the edge 17 cm
    ahead onto the platform, so the step up is a long one (0.27 m). It failed (4.1 mm of ZMP
    margin at 10.01 s, the rear foot lifting) until the plan had the lifting foot unloaded
    through its heel's rise between levels (zmp_transfer_early).</description>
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

<scenario name="stand_torque_too_strict" duration="2" version="1" expect="fail" expect_reason="torque">
  <description>Standing with bent knees needs well over 5 % of the knees' nominal torque:
    a criterion the stand cannot meet, so the torque judge must fail it.</description>
  <criteria fall="forbid" min_zmp_margin="0.02" joint_limits="strict"
            max_torque_ratio="0.05" max_final_error="0.02"/>
</scenario>

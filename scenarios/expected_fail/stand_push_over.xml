<scenario name="stand_push_over" duration="4" version="1" expect="fail" expect_reason="fall">
  <description>A 300 N shove on the torso for 0.3 s (90 N s) while standing: far beyond what
    a joint-space standing servo can absorb, so the robot must be judged as fallen.</description>
  <events>
    <push at="1.0" body="torso" force="300 0 0" duration="0.3"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.02" joint_limits="strict"
            max_torque_ratio="3.0" max_final_error="10"/>
</scenario>

<scenario name="side_step_out_of_reach" duration="10" version="1" expect="fail" expect_reason="joint_limits">
  <description>A stance widened to 0.38 and then 0.40 m between the feet's centres, as a newcomer
    might try from nc_side_left: wider than the legs reach. The plan check must refuse the walk before
    any physics at the first step whose foot the leg cannot reach, in the leg's own terms
    (distance from the hip against thigh + shank), and print nothing computed from the missed
    foot.</description>

  <gait step_time="0.8" double_support="0.2" com_height="0.72" swing_height="0.04" preview="1.6"/>
  <walk>
    <step lx="0" ly="0.38"/>
    <step lx="0" ly="0.38"/>
    <step lx="0" ly="0.40"/>
    <step lx="0" ly="0.40"/>
  </walk>

  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

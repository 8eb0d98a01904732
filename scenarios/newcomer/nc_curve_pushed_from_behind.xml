<scenario name="nc_curve_pushed_from_behind" duration="14" version="1" expect="pass">
  <description>A curve of 1.2 m radius to the left in 0.12 m steps of 0.8 s, pushed 5 N·s
    along +x at 8.3 s, late in a single support. Written from the format v1 reference alone, as
    a newcomer would: only v1's gait attributes. The stepping moves the flying foot's landing
    on and raises its swing, with 0.21 s left; raised the full 1.5 cm, the walk failed (1.36 x
    r_hip_pitch, the knee at 1.06 x its speed limit). The raise is now as high as a descent of at most 0.15 m/s allows, and less
    where the plan leaves the swing's knee less headroom (app/control/walk_controller.cpp;
    the same push on the straight walk, a test in tests/app/sim/walk_test.cpp, met 1.01 x knee
    speed a step later without that).</description>
  <gait step_time="0.8" double_support="0.2" swing_height="0.04"/>
  <walk>
    <step lx="0.06" ly="0.18"/>
    <step lx="0.12" ly="0.18" yaw_deg="5.7" repeat="13"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events>
    <push at="8.3" body="torso" force="50 0 0" duration="0.1"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

<scenario name="flat_backward_0.7kmh" duration="24" version="1" expect="pass">
  <description>32 steps backwards on flat ground at the real robot's
    0.7 km/h: 0.13 m steps every 0.6 s (0.1 s double support), a half step to start and one
    to stop, then the feet side by side. Only format v1's gait is written. 0.14 m steps still
    pass (0.80 km/h); at 0.15 m the walk drifts sideways and the measured ZMP reaches the
    support foot's outer heel corner (0 mm margin, first at step 17).</description>
  <gait step_time="0.6" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="-0.065" ly="0.18"/>
    <step lx="-0.13" ly="0.18" repeat="30"/>
    <step lx="-0.065" ly="0.18"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>

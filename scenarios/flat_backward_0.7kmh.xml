<scenario name="flat_backward_0.7kmh" duration="24" version="1" expect="pass">
  <description>32 steps backwards on flat ground at the real robot's
    0.7 km/h: 0.13 m steps every 0.6 s (0.1 s double support), a half step to start and one
    to stop, then the feet side by side. Only format v1's gait is written. Since the shaping
    lands each step back toe first, steps up to 0.20 m pass (flat_backward_1.1kmh); landed
    heel first, 0.15 m steps drifted sideways until the measured ZMP reached the support
    foot's outer heel corner (0 mm margin at step 17).</description>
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

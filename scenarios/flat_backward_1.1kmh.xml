<scenario name="flat_backward_1.1kmh" duration="24" version="1" expect="pass">
  <description>32 steps backwards on flat ground at 1.1 km/h, faster than the paper's 1 km/h:
    0.20 m steps every 0.6 s (0.1 s double support), a half step to start and one to stop,
    then the feet side by side. Only format v1's gait is written, as in flat_backward_0.7kmh;
    the shaping lands each step back toe first (toe_off_reversed "backwards"), which is what
    takes it past 0.14 m steps (0.80 km/h, issue 13). 0.21 m steps are refused in the plan:
    the swing knee 0.2 % past its speed limit at step 3.</description>
  <gait step_time="0.6" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="-0.10" ly="0.18"/>
    <step lx="-0.20" ly="0.18" repeat="30"/>
    <step lx="-0.10" ly="0.18"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>

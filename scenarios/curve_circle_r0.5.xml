<scenario name="curve_circle_r0.5" duration="30" version="1" expect="pass">
  <description>A full circle to the left of radius 0.5 m: 0.1045 m
    steps turning 12 degrees each (0.1045 m = 2 x 0.5 m x sin 6 deg), half a step and half
    the turn to start and to stop. Only format v1's gait is written. The same circle passes at
    0.6 s steps (0.61 km/h) and tighter, 15 degrees a step (0.4 m); at 0.5 s steps the
    measured ZMP reaches the support foot's edge.</description>
  <gait step_time="0.8" double_support="0.1" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0.0523" ly="0.18" yaw_deg="6"/>
    <step lx="0.1045" ly="0.18" yaw_deg="12" repeat="29"/>
    <step lx="0" ly="0.18" yaw_deg="6"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="fixed"/>
</scenario>

<scenario name="flat_straight_0.7kmh" duration="26" version="1" expect="pass">
  <description>26 steps straight ahead on flat ground at the paper's real-robot speed: 0.17 m
    steps every 0.8 s (0.72 km/h over the walking phase). Toe-off (14 deg) and a ZMP reference
    4 cm behind the sole centre keep the ankles inside Table I's +-25 deg and the trailing leg
    within reach; a 0.1 s double support keeps the knee under its 5.24 rad/s.</description>
  <gait step_time="0.8" double_support="0.1"
        swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0.08" ly="0.18"/>
    <step lx="0.17" ly="0.18" repeat="24"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="follow"/>
</scenario>

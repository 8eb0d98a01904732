<scenario name="walk_slow" duration="14" version="1" expect="pass">
  <description>Ten short steps forward (0.08 m at 0.8 s, about 0.36 km/h), then the feet side
    by side: the rung between stepping in place and the paper's 0.7 km/h.</description>
  <gait step_time="0.8" double_support="0.2" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0.04" ly="0.18"/>
    <step lx="0.08" ly="0.18" repeat="9"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="follow"/>
</scenario>

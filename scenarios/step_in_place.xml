<scenario name="step_in_place" duration="10" version="1" expect="pass">
  <description>Eight steps on the spot (lx = 0): weight shifts from foot to foot and each foot
    lifts 3 cm. The rung between standing and walking.</description>
  <gait step_time="0.8" double_support="0.2" swing_height="0.025" preview="1.6"/>
  <walk>
    <step lx="0" ly="0.18" repeat="8"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="front"/>
</scenario>

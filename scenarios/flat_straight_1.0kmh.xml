<scenario name="flat_straight_1.0kmh" duration="22" version="1" expect="pass">
  <description>28 steps straight ahead on flat ground at the paper's simulated speed: 0.175 m
    steps every 0.6 s (1.0 km/h over the walking phase). At this cadence the swing leg's own
    momentum moves the ZMP the whole body needs 6-8 cm off the cart-table's, so the COM is
    corrected by Kajita's second preview stage (zmp_correction). The trailing heel rises over
    the last 50 ms of double support (toe_off_lead) so the knee bends before lift-off instead
    of reversing at 6.5 rad/s; toe-off peaks early (30 % of the swing) and the foot is flat
    again at 70 %, before its knee must straighten for landing.</description>
  <gait step_time="0.6" double_support="0.1"
        swing_height="0.02" preview="1.6"/>
  <walk>
    <step lx="0.09" ly="0.18"/>
    <step lx="0.175" ly="0.18" repeat="26"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="follow"/>
</scenario>

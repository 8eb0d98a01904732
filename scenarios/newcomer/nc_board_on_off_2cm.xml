<scenario name="nc_board_on_off_2cm" duration="32" version="1" expect="pass">
  <description>Onto a 2 cm board 0.8 m long and off its far end, facing forward, in 8 cm steps
    of 1.2 s. Written from the format v1 reference alone, as a newcomer would: only v1's
    gait attributes; the planner shapes the rest. A walk that climbs and descends lands
    toe first on its steps down alone (toe_off_reversed="descents"); landing heel first
    everywhere, as before, its shaping found no fit.</description>
  <terrain>
    <box pos="1.1 0 0.01" size="0.4 0.8 0.01"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" swing_height="0.05"/>
  <walk terrain="follow">
    <step lx="0.04" ly="0.18"/>
    <step lx="0.08" ly="0.18" repeat="22"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

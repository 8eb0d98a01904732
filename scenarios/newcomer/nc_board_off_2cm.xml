<scenario name="nc_board_off_2cm" duration="16" version="1" expect="pass">
  <description>Off the end of a 2 cm board facing forward, in short steps of 6 cm at 1.0 s.
    Written from the format v1 reference alone, as a newcomer would: only v1's gait
    attributes; the planner shapes the rest. Terrain following keeps each landing whole on
    the board or clear of its end (`rh1bench plan --csv` shows the feet): the fifth 0.10 m
    step is cut to 0.06 m and the four 6 cm steps mark time at x = 0.505 (`plan`: "4 steps
    ... left in place"), one foot then stands over the end with its toe out, and the last
    0.10 m step goes down 0.14 m ahead. That foot was once planned with its heel 5 mm past
    the riser behind it, came down a few millimetres back, against the riser, and the walk
    fell: a landing's heel keeps 1 cm from a riser behind it now (lag/planning/foothold.cpp).</description>
  <terrain>
    <box pos="0 0 0.01" size="0.62 0.8 0.01"/>
  </terrain>
  <gait step_time="1.0" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="0.1" ly="0.18" repeat="5"/>
    <step lx="0.06" ly="0.18" repeat="4"/>
    <step lx="0.1" ly="0.18" repeat="2"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>

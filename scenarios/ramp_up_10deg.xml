<scenario name="ramp_up_10deg" duration="34" version="1" expect="pass">
  <description>Flat floor, up a 10 deg ramp (0.8 m, the 0.14 m rise of the 5 deg ramps) and
    0.65 m on along the platform at its top in 0.08 m steps of 0.85 s, every landing's rise and
    pitch taken from the terrain under it (terrain="follow"). Only format v1's gait attributes:
    the shaping chooses the rest. Its first 40 plans leave a foot out of reach at the end of a
    stance up the slope, and the rescue (rh1bench plan says how it went) lowers the COM into
    reach, then finds the fit with CRS2 and the constrained local search: the pelvis leaning
    1.08 x the slope, 22 deg of toe-off, a 20 mm swing. The hand-tuned gait this file carried
    until then (shaping off, lean 1.05, 20 deg of toe-off, the heel rising through the whole
    double support, 5 cm of edge clearance) kept 28.2 mm and 0.978 x r_hip_pitch; the shaped
    one keeps less torque in hand (scenarios/baseline.json).</description>
  <terrain>
    <ramp x="0.6" length="0.8" width="1.6" angle_deg="10"/>
    <box pos="2.4 0 0.0705" size="1.0 0.8 0.0705"/>
  </terrain>
  <gait step_time="0.85" double_support="0.1" com_height="0.749" swing_height="0.025"
        preview="1.6"/>
  <walk terrain="follow">
    <step lx="0.06" ly="0.18"/>
    <step lx="0.08" ly="0.18" repeat="25"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>

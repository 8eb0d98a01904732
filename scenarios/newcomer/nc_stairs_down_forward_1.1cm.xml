<scenario name="nc_stairs_down_forward_1.1cm" duration="34" version="1" expect="pass">
  <description>Down four 1.1 cm stairs facing forward (0.18 m treads) from a 4.4 cm landing,
    in steps as long as the treads, 1.4 s each. Written from the format v1 reference alone,
    as a newcomer would: only v1's gait attributes; the planner shapes the rest (each foot
    lands on its toe, the trailing heel rises in the double support, the COM starts lower).
    The highest forward descent found to pass (issue 17): 1.2 and 1.5 cm do not plan at 1.2
    or 1.4 s (the stance ankle past -25 deg or a foot out of reach), nor does 1 cm at 1.0 s
    with 0.20 m treads; at 1.0 s on 0.18 m treads 1 cm plans and a toe strikes a nosing in
    the run. It fits only through the shaping's retry (a foot out of reach after the first
    try). 5 cm stairs facing forward stay out of reach: expected_fail/nc_stairs_down_forward_5cm
    and docs/deviations.md.</description>
  <terrain>
    <box pos="0 0 0.022" size="0.6 0.8 0.022"/>
    <stairs x="0.60" z="0.044" count="4" rise="-0.011" tread="0.18" width="1.6"/>
  </terrain>
  <gait step_time="1.4" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="0.1" ly="0.18" repeat="4"/>
    <step lx="0.05" ly="0.18" repeat="2"/>
    <step lx="0.18" ly="0.18" repeat="6"/>
    <step lx="0.1" ly="0.18" repeat="2"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
  <video camera="side"/>
</scenario>
